//! The BRDF views of a model file, on the GPU: the chapter's Phong and Blinn-Phong as files give
//! the image slice (every sample, several φd) and the albedo curve of the f64 mirror within
//! 1/1024.

use specular_lab::analysis::slice::{MIN_SLICE_SAMPLES, slice};
use specular_lab::experiments::albedo_curve::albedo_curve;

use crate::common;

const TOLERANCE: f64 = 1.0 / 1024.0;

#[test]
fn the_chapters_models_as_files_slice_within_1_1024_of_the_f64_mirror() {
    common::for_each_shipped_lobe_pair(&[1.0, 8.0, 32.0, 128.0], |file, n, on_gpu, mirror| {
        for phi_d in [90.0, 0.0, 45.0] {
            let a = slice(on_gpu, MIN_SLICE_SAMPLES, phi_d).expect("evaluates");
            let b = slice(mirror, MIN_SLICE_SAMPLES, phi_d).expect("f64");
            let worst = common::max_abs_difference(&a.values, &b.values);
            eprintln!("{file} n {n} φd {phi_d}: worst {worst:.2e}");
            assert!(worst < TOLERANCE, "{file} n {n} φd {phi_d}: {worst}");
        }
        let incidences = [0.0, 30.0, 60.0, 85.0];
        let a = albedo_curve(on_gpu, &incidences).expect("evaluates");
        let b = albedo_curve(mirror, &incidences).expect("f64");
        for (x, y) in a.estimates.iter().zip(&b.estimates) {
            let allowed = TOLERANCE + x.error + y.error;
            assert!(
                (x.value - y.value).abs() < allowed,
                "{file} n {n}: {x:?} {y:?}"
            );
        }
    });
}
