//! Fuzz target `cli_args`: every input must keep the properties of
//! `specular_lab::invariants::cli_args`; a broken one is a crash, kept by libFuzzer as an artifact.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(property) = specular_lab::invariants::cli_args(data) {
        panic!("{property}");
    }
});
