//! Fuzz target `scene_toml`: every input must keep the properties of
//! `specular_lab::invariants::scene_toml`; a broken one is a crash, kept by libFuzzer as an artifact.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(property) = specular_lab::invariants::scene_toml(data) {
        panic!("{property}");
    }
});
