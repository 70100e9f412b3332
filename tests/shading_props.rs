//! Property tests of the f64 mirror and its f32 twin (the WGSL's formulation) on random and
//! extreme inputs.

// The contract's values (0 and 1) are exact: compared exactly on purpose.
#![allow(clippy::float_cmp)]

use glam::{DVec3, Vec3};
use proptest::prelude::*;
use specular_lab::shading::{self, MAX_SHININESS, Model, normalization_factor, twin};

fn model() -> impl Strategy<Value = Model> {
    prop_oneof![Just(Model::Phong), Just(Model::BlinnPhong)]
}

/// Shininess over the whole accepted range, log-uniform, with the ends and 0 included.
fn shininess() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.0),
        Just(MAX_SHININESS),
        Just(1e-7),
        (-7.0f64..7.0).prop_map(|e| 10f64.powf(e)),
    ]
}

/// A vector of random direction and a length from 1e-6 to 1e6.
fn vector() -> impl Strategy<Value = DVec3> {
    (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0, -6.0f64..6.0)
        .prop_filter("not zero", |(x, y, z, _)| x * x + y * y + z * z > 1e-6)
        .prop_map(|(x, y, z, e)| DVec3::new(x, y, z).normalize() * 10f64.powf(e))
}

fn normal() -> impl Strategy<Value = DVec3> {
    vector().prop_map(DVec3::normalize)
}

/// The upper bound of a lobe: 1, or the normalization factor.
fn bound(model: Model, n: f64, normalized: bool) -> f64 {
    if normalized {
        normalization_factor(model, n)
    } else {
        1.0
    }
}

/// A unit direction in the plane spanned by `n` and the unit `t` ⟂ `n`, at `deg` from `n`.
fn in_plane(n: DVec3, t: DVec3, deg: f64) -> DVec3 {
    let r = deg.to_radians();
    n * r.cos() + t * r.sin()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]

    #[test]
    fn mirror_and_twin_are_finite_and_bounded(
        m in model(), n in shininess(), normalized in any::<bool>(),
        nrm in normal(), l in vector(), v in vector(),
    ) {
        let terms = shading::light_terms(nrm, l, v, m, n, normalized);
        let max = bound(m, n, normalized);
        prop_assert!(terms.specular.is_finite() && terms.diffuse.is_finite());
        prop_assert!((0.0..=max * (1.0 + 1e-12)).contains(&terms.specular), "{terms:?}");
        prop_assert!((0.0..=1.0 + 1e-12).contains(&terms.diffuse));
        let (d, s) = twin::light_terms(nrm.as_vec3(), l.as_vec3(), v.as_vec3(), m, n as f32, normalized);
        let max32 = twin::normalization_factor(m, n as f32).max(1.0) * 1.000_01;
        prop_assert!(d.is_finite() && s.is_finite());
        prop_assert!((0.0..=max32).contains(&s), "twin spec {s}");
        prop_assert!((0.0..=1.000_001).contains(&d), "twin diffuse {d}");
    }

    #[test]
    fn specular_does_not_increase_with_the_angle(
        m in model(), n in shininess(), nrm in normal(),
        incidence in 0.0f64..89.0, a in 0.0f64..180.0, b in 0.0f64..180.0,
    ) {
        // In the plane of incidence: L at `incidence` on one side; V at α from the mirror
        // direction, toward the normal and beyond. The larger α gives the smaller value.
        let t = nrm.any_orthonormal_vector();
        let l = in_plane(nrm, t, -incidence);
        let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
        let spec = |alpha: f64| {
            let v = in_plane(nrm, t, incidence - alpha);
            shading::light_terms(nrm, l, v, m, n, false).specular
        };
        let spec32 = |alpha: f64| {
            let v = in_plane(nrm, t, incidence - alpha);
            twin::light_terms(nrm.as_vec3(), l.as_vec3(), v.as_vec3(), m, n as f32, false).1
        };
        prop_assert!(spec(hi) <= spec(lo) + 1e-12, "{} > {}", spec(hi), spec(lo));
        // The twin rounds its inputs to f32: allow its rounding, not a rise.
        prop_assert!(spec32(hi) <= spec32(lo) + 1e-6);
    }

    #[test]
    fn degenerate_cases_follow_the_contract(
        m in model(), n in shininess(), normalized in any::<bool>(),
        nrm in normal(), v in vector(), below in 0.0f64..1.0,
    ) {
        let t = nrm.any_orthonormal_vector();
        // Light exactly at the point: no contribution.
        prop_assert_eq!(shading::light_terms(nrm, DVec3::ZERO, v, m, n, normalized), shading::LightTerms::default());
        let (d, s) = twin::light_terms(nrm.as_vec3(), Vec3::ZERO, v.as_vec3(), m, n as f32, normalized);
        prop_assert_eq!((d, s), (0.0, 0.0));
        // Light below the surface: nothing, for both models.
        let l_below = t - below * nrm - 1e-3 * nrm;
        prop_assert_eq!(shading::light_terms(nrm, l_below, v, m, n, normalized), shading::LightTerms::default());
        let (d, s) = twin::light_terms(nrm.as_vec3(), l_below.as_vec3(), v.as_vec3(), m, n as f32, normalized);
        prop_assert_eq!((d, s), (0.0, 0.0));
        // Viewer below the surface: diffuse only.
        let l_above = t + 0.5 * nrm;
        let v_below = t - (below + 1e-3) * nrm;
        let terms = shading::light_terms(nrm, l_above, v_below, m, n, normalized);
        prop_assert!(terms.diffuse > 0.0);
        prop_assert_eq!(terms.specular, 0.0);
        let (_, s) = twin::light_terms(nrm.as_vec3(), l_above.as_vec3(), v_below.as_vec3(), m, n as f32, normalized);
        prop_assert_eq!(s, 0.0);
    }

    #[test]
    fn shininess_zero_is_one_wherever_the_cosine_is_positive(
        m in model(), nrm in normal(), incidence in 0.0f64..80.0, alpha in 0.0f64..80.0,
    ) {
        let t = nrm.any_orthonormal_vector();
        let l = in_plane(nrm, t, -incidence);
        let v = in_plane(nrm, t, (incidence - alpha).max(-80.0));
        prop_assert_eq!(shading::light_terms(nrm, l, v, m, 0.0, false).specular, 1.0);
        let (_, s) = twin::light_terms(nrm.as_vec3(), l.as_vec3(), v.as_vec3(), m, 0.0, false);
        prop_assert_eq!(s, 1.0);
    }
}
