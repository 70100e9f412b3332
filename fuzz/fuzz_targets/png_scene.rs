//! Fuzz target `png_scene`: every input must keep the properties of
//! `specular_lab::invariants::png_scene`; a broken one is a crash, kept by libFuzzer as an artifact.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(property) = specular_lab::invariants::png_scene(data) {
        panic!("{property}");
    }
});
