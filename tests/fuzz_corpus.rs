//! The fuzzing corpus replayed on stable Rust: every input the fuzz targets keep (seeds, and
//! each crash or hang they found, fixed since) must still keep the target's properties
//! (`specular_lab::invariants`), so CI guards them without a nightly toolchain.

use std::path::Path;

#[test]
fn every_kept_fuzz_input_still_keeps_its_target_properties() {
    let corpus = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus");
    let counts = specular_lab::invariants::replay_corpus(&corpus)
        .unwrap_or_else(|broken| panic!("inputs that break their target's properties:\n{broken}"));
    // A folder that lost its files would pass vacuously: each target has its seeds at least.
    for (target, inputs) in counts {
        assert!(
            inputs >= 5,
            "fuzz/corpus/{target} holds only {inputs} inputs"
        );
    }
}
