//! Fuzz target `model_file`: every input must keep the properties of
//! `specular_lab::invariants::model_file`; a broken one is a crash, kept by libFuzzer as an
//! artifact.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(property) = specular_lab::invariants::model_file(data) {
        panic!("{property}");
    }
});
