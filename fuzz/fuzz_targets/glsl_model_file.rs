//! Fuzz target `glsl_model_file`: every input, read as a `.glsl` model file, must keep the
//! properties of `specular_lab::invariants::glsl_model_file`; a broken one is a crash, kept by
//! libFuzzer as an artifact.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(property) = specular_lab::invariants::glsl_model_file(data) {
        panic!("{property}");
    }
});
