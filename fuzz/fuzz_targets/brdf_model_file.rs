//! Fuzz target `brdf_model_file`: every input, read as a `.brdf` (BRDF Explorer) model file,
//! must keep the properties of `specular_lab::invariants::brdf_model_file`; a broken one is a
//! crash, kept by libFuzzer as an artifact.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(property) = specular_lab::invariants::brdf_model_file(data) {
        panic!("{property}");
    }
});
