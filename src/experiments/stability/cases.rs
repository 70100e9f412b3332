//! The case set: over a million deterministic inputs given a seed, per model and decade of
//! shininess: random configurations in and near the lobe, chosen angles, the contract's
//! degenerate cases and monotonic sweeps.

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI, TAU};

use glam::{DQuat, DVec3, Vec3};
use rand_core::{Rng as _, SeedableRng as _};
use rand_xoshiro::SplitMix64;

use rayon::prelude::*;

use super::{CaseKind, CaseSet, Decade, Sweep, decades};
use crate::gpu::stability::StabilityCase;
use crate::shading::Model;

/// Cases of each sweep.
pub(super) const SWEEP_LEN: usize = 2000;

/// Sweeps of each model × decade.
pub(super) const SWEEPS_PER_ROW: usize = 2;

/// Cases of each model × decade, the sweeps included: 2 models × 16 decades × 32 000 = 1 024 000.
const CASES_PER_ROW: usize = 32_000;

/// Share of the non-sweep cases that ask for the normalized lobe.
const NORMALIZED_SHARE: f64 = 0.05;

/// Random shininess values (beside the decade's own) that get the edge and degenerate batteries.
const BATTERY_VALUES: usize = 7;

/// Frames (rotations, lengths) each edge angle is tried in.
const EDGE_REPS: usize = 6;

/// splitmix64 (Steele, Lea and Flood) with the draws the case set needs: tiny, fast and good
/// enough to scatter test inputs.
struct Rng(SplitMix64);

impl Rng {
    fn new(seed: u64) -> Self {
        let mut rng = Self(SplitMix64::seed_from_u64(seed));
        // One step so that nearby seeds start far apart.
        rng.next_u64();
        rng
    }

    fn next_u64(&mut self) -> u64 {
        self.0.next_u64()
    }

    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in (0, 1].
    fn unit_open(&mut self) -> f64 {
        1.0 - self.unit()
    }

    fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    fn below(&mut self, n: usize) -> usize {
        (self.unit() * n as f64) as usize % n.max(1)
    }

    /// Log-uniform in [lo, hi], both positive.
    fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + self.unit() * (hi.ln() - lo.ln())).exp()
    }

    /// Uniform on the unit sphere.
    fn sphere(&mut self) -> DVec3 {
        let z = 2.0 * self.unit() - 1.0;
        let phi = TAU * self.unit();
        let r = (1.0 - z * z).max(0.0).sqrt();
        DVec3::new(r * phi.cos(), z, r * phi.sin())
    }

    /// Uniform on the upper (+y) hemisphere.
    fn hemisphere(&mut self) -> DVec3 {
        let d = self.sphere();
        DVec3::new(d.x, d.y.abs(), d.z)
    }

    /// A unit vector perpendicular to the unit vector `a`, uniform around it.
    fn perpendicular(&mut self, a: DVec3) -> DVec3 {
        let (p, q) = a.any_orthonormal_pair();
        let b = TAU * self.unit();
        p * b.cos() + q * b.sin()
    }

    /// A uniformly random rotation (Shoemake's method).
    fn rotation(&mut self) -> DQuat {
        let (u1, u2, u3) = (self.unit(), TAU * self.unit(), TAU * self.unit());
        let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
        DQuat::from_xyzw(a * u2.sin(), a * u2.cos(), b * u3.sin(), b * u3.cos()).normalize()
    }
}

/// The shading parameters of a case.
#[derive(Clone, Copy, Debug)]
struct Lobe {
    model: Model,
    shininess: f32,
    normalized: bool,
}

/// A configuration in the local frame, where the unit normal is +y.
#[derive(Clone, Copy, Debug)]
struct Local {
    l: DVec3,
    v: DVec3,
}

/// How a local configuration is placed: the frame's rotation and the lengths of N, L and V.
#[derive(Clone, Copy, Debug)]
struct Place {
    rotation: DQuat,
    normal: f64,
    light: f64,
    view: f64,
}

impl Place {
    const UNIT: Self = Self {
        rotation: DQuat::IDENTITY,
        normal: 1.0,
        light: 1.0,
        view: 1.0,
    };

    fn with_lengths(self, light: f64, view: f64) -> Self {
        Self {
            light,
            view,
            ..self
        }
    }
}

/// The largest relevant angle of a model: α up to 180° (Phong), θh up to 90° (Blinn-Phong).
fn max_angle(model: Model) -> f64 {
    match model {
        Model::Phong => PI,
        Model::BlinnPhong => FRAC_PI_2,
    }
}

/// Phong: L with cos(incidence) `cos_i`, V at angle `alpha` from R = reflect(−L, N).
fn phong_at(rng: &mut Rng, alpha: f64, cos_i: f64) -> Local {
    let sin_i = (1.0 - cos_i * cos_i).max(0.0).sqrt();
    let l = DVec3::new(sin_i, cos_i, 0.0);
    let r = DVec3::new(-sin_i, cos_i, 0.0);
    let v = r * alpha.cos() + rng.perpendicular(r) * alpha.sin();
    Local { l, v }
}

/// Blinn-Phong: H at angle `theta` from N, L at angle acos(`cos_psi`) from H, V = L mirrored
/// about H (V = 2(H·L)H − L), so that the half vector of L and V is H.
fn blinn_at(rng: &mut Rng, theta: f64, cos_psi: f64) -> Local {
    let h = DVec3::new(theta.sin(), theta.cos(), 0.0);
    let sin_psi = (1.0 - cos_psi * cos_psi).max(0.0).sqrt();
    let l = h * cos_psi + rng.perpendicular(h) * sin_psi;
    let v = 2.0 * h.dot(l) * h - l;
    Local { l, v }
}

/// The model's construction at `angle` with L (Phong) or the L–H angle (Blinn-Phong) random.
fn at_angle(rng: &mut Rng, model: Model, angle: f64) -> Local {
    let c = rng.unit_open();
    match model {
        Model::Phong => phong_at(rng, angle, c),
        Model::BlinnPhong => blinn_at(rng, angle, c),
    }
}

/// The angle to a configuration's reflected direction at which the lobe has fallen to about
/// e^(−1/2): sqrt(1/n), capped at the model's largest angle.
fn lobe_width(model: Model, shininess: f32) -> f64 {
    if shininess > 0.0 {
        (1.0 / f64::from(shininess)).sqrt().min(max_angle(model))
    } else {
        max_angle(model)
    }
}

/// Applies a signed permutation of the axes: exact in f32, so exact zeros stay exact.
fn permute(v: Vec3, perm: [usize; 3], signs: [f32; 3]) -> Vec3 {
    let a = v.to_array();
    Vec3::new(
        a[perm[0]] * signs[0],
        a[perm[1]] * signs[1],
        a[perm[2]] * signs[2],
    )
}

/// A random signed permutation of the axes.
fn random_axes(rng: &mut Rng) -> ([usize; 3], [f32; 3]) {
    const PERMS: [[usize; 3]; 6] = [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ];
    let perm = PERMS[rng.below(6)];
    let mut signs = [1.0; 3];
    for s in &mut signs {
        if rng.chance(0.5) {
            *s = -1.0;
        }
    }
    (perm, signs)
}

/// Collects the cases of one model × decade.
struct Chunk {
    cases: Vec<StabilityCase>,
    kinds: Vec<CaseKind>,
    sweeps: Vec<Sweep>,
}

impl Chunk {
    fn push(&mut self, kind: CaseKind, lobe: Lobe, normal: Vec3, light: Vec3, view: Vec3) {
        self.cases.push(StabilityCase::new(
            normal,
            light,
            view,
            lobe.model,
            lobe.shininess,
            lobe.normalized,
        ));
        self.kinds.push(kind);
    }

    /// Places a local configuration and rounds it to f32.
    fn place(&mut self, kind: CaseKind, lobe: Lobe, local: Local, place: Place) {
        let q = place.rotation;
        self.push(
            kind,
            lobe,
            (q * (DVec3::Y * place.normal)).as_vec3(),
            (q * (local.l * place.light)).as_vec3(),
            (q * (local.v * place.view)).as_vec3(),
        );
    }
}

/// The angles the edge battery tries: near 0, in units of the lobe width, and the edges of the
/// model's range.
fn edge_angles(model: Model, shininess: f32) -> Vec<f64> {
    let mut out = vec![0.0, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1];
    if shininess > 0.0 {
        let w = (1.0 / f64::from(shininess)).sqrt();
        for k in [0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0] {
            if k * w < max_angle(model) {
                out.push(k * w);
            }
        }
    }
    out.extend([FRAC_PI_4, FRAC_PI_2 - 1e-6, FRAC_PI_2, FRAC_PI_2 + 1e-6, PI]);
    out
}

/// Each edge angle in [`EDGE_REPS`] frames: one axis-aligned at unit lengths, the others
/// rotated, with L or V scaled to 1e-6 or 1e6, and N to a random length.
fn edge_battery(rng: &mut Rng, chunk: &mut Chunk, lobe: Lobe) {
    for angle in edge_angles(lobe.model, lobe.shininess) {
        for rep in 0..EDGE_REPS {
            let local = at_angle(rng, lobe.model, angle);
            let mut place = Place::UNIT;
            if rep > 0 {
                place.rotation = rng.rotation();
            }
            match rep {
                1 => place.light = 1e-6,
                2 => place.light = 1e6,
                3 => place.view = 1e-6,
                4 => place.view = 1e6,
                5 => place.normal = rng.log_uniform(1e-3, 1e3),
                _ => {}
            }
            let lobe = Lobe {
                normalized: rng.chance(NORMALIZED_SHARE),
                ..lobe
            };
            chunk.place(CaseKind::AngleEdge, lobe, local, place);
        }
    }
}

/// The contract's special cases, in rotated frames, plus exact ones in axis-permuted frames.
fn degenerate_battery(rng: &mut Rng, chunk: &mut Chunk, lobe: Lobe) {
    const KIND: CaseKind = CaseKind::Degenerate;
    let grazing = (89.999_f64).to_radians();
    let width = lobe_width(lobe.model, lobe.shininess);
    for _ in 0..3 {
        let lobe = Lobe {
            normalized: rng.chance(NORMALIZED_SHARE),
            ..lobe
        };
        let place = Place {
            rotation: rng.rotation(),
            ..Place::UNIT
        };
        let up = |rng: &mut Rng| rng.hemisphere();
        let tilted = |angle: f64, rng: &mut Rng| {
            let t = rng.perpendicular(DVec3::Y);
            DVec3::Y * angle.cos() + t * angle.sin()
        };
        let mut locals = vec![
            // L = 0, N = 0 (placed with a zero normal below) and V = 0.
            Local {
                l: DVec3::ZERO,
                v: up(rng),
            },
            Local {
                l: up(rng),
                v: up(rng),
            },
            Local {
                l: up(rng),
                v: DVec3::ZERO,
            },
        ];
        // Light below the surface, barely to straight below, viewer anywhere above.
        for a in [FRAC_PI_2 + 1e-6, FRAC_PI_2 + 1e-3, 2.0 * PI / 3.0, PI] {
            locals.push(Local {
                l: tilted(a, rng),
                v: up(rng),
            });
        }
        // Light grazing at 89.999°: viewer in the mirror direction (α = 0, or H = N) and
        // anywhere above.
        locals.push(match lobe.model {
            Model::Phong => phong_at(rng, 0.0, grazing.cos()),
            Model::BlinnPhong => blinn_at(rng, 0.0, grazing.cos()),
        });
        locals.push(Local {
            l: tilted(grazing, rng),
            v: up(rng),
        });
        // Viewer below the surface, barely to straight below.
        for a in [FRAC_PI_2 + 1e-6, 100f64.to_radians(), PI] {
            locals.push(Local {
                l: up(rng),
                v: tilted(a, rng),
            });
        }
        // L = −V, light above and light below.
        let l = up(rng);
        locals.push(Local { l, v: -l });
        locals.push(Local { l: -l, v: l });
        for (i, local) in locals.into_iter().enumerate() {
            let place = if i == 1 {
                Place {
                    normal: 0.0,
                    ..place
                }
            } else {
                place
            };
            chunk.place(KIND, lobe, local, place);
        }
        // Extreme lengths of L and V (and N), at the lobe's width.
        let angle = width.min(0.1);
        for (light, view) in [(1e-6, 1e6), (1e6, 1e-6), (1e-6, 1e-6), (1e6, 1e6)] {
            let local = at_angle(rng, lobe.model, angle);
            chunk.place(KIND, lobe, local, place.with_lengths(light, view));
        }
        for normal in [1e-6, 1e6] {
            let local = at_angle(rng, lobe.model, angle);
            chunk.place(KIND, lobe, local, Place { normal, ..place });
        }
    }
    exact_surface_cases(rng, chunk, lobe);
}

/// Light, then viewer, exactly in the tangent plane, built so that N·L (N·V) is exactly 0 in
/// f32 and in f64 even after normalization: N on an axis with L free of that axis, or
/// N ∝ (1, 1, 0) with L ∝ (−1, 1, c), in a randomly signed and permuted frame.
fn exact_surface_cases(rng: &mut Rng, chunk: &mut Chunk, lobe: Lobe) {
    for diagonal in [false, true] {
        for viewer in [false, true] {
            let (perm, signs) = random_axes(rng);
            let k = rng.log_uniform(0.1, 10.0) as f32;
            let j = rng.log_uniform(0.1, 10.0) as f32;
            let c = rng.unit() as f32 * 2.0 - 1.0;
            let (normal, in_plane, above) = if diagonal {
                let a = rng.unit() as f32;
                (
                    Vec3::new(k, k, 0.0),
                    Vec3::new(-j, j, c * j),
                    Vec3::new(0.5 + a, 0.5 - a * 0.5, c),
                )
            } else {
                let a = rng.hemisphere().as_vec3();
                (Vec3::new(0.0, k, 0.0), Vec3::new(j, 0.0, c * j), a)
            };
            let (light, view) = if viewer {
                (above, in_plane)
            } else {
                (in_plane, above)
            };
            chunk.push(
                CaseKind::Degenerate,
                lobe,
                permute(normal, perm, signs),
                permute(light, perm, signs),
                permute(view, perm, signs),
            );
        }
    }
}

/// A random shininess in the decade, log-uniform ((0, 1e-7] draws from [1e-12, 1e-7]).
fn random_shininess(rng: &mut Rng, decade: &Decade) -> f32 {
    let n = if decade.hi == 0.0 {
        0.0
    } else if decade.lo == 0.0 {
        rng.log_uniform(1e-12, decade.hi) as f32
    } else {
        rng.log_uniform(decade.lo, decade.hi) as f32
    };
    if decade.contains(n) {
        n
    } else {
        decade.representative()
    }
}

/// Random cases: 40 % in or near the lobe, 30 % L and V on the upper hemisphere, 30 % on the
/// full sphere; 1 in 8 in the axis frame, the rest rotated; random lengths.
fn random_cases(rng: &mut Rng, chunk: &mut Chunk, model: Model, decade: &Decade, count: usize) {
    for _ in 0..count {
        let shininess = if rng.chance(0.25) {
            decade.representative()
        } else {
            random_shininess(rng, decade)
        };
        let lobe = Lobe {
            model,
            shininess,
            normalized: rng.chance(NORMALIZED_SHARE),
        };
        let u = rng.unit();
        let local = if u < 0.4 {
            let reach = (4.0 * lobe_width(model, shininess)).min(max_angle(model));
            let angle = reach * rng.unit();
            at_angle(rng, model, angle)
        } else if u < 0.7 {
            Local {
                l: rng.hemisphere(),
                v: rng.hemisphere(),
            }
        } else {
            Local {
                l: rng.sphere(),
                v: rng.sphere(),
            }
        };
        let rotation = if rng.chance(0.125) {
            DQuat::IDENTITY
        } else {
            rng.rotation()
        };
        let place = Place {
            rotation,
            normal: rng.log_uniform(0.1, 10.0),
            light: rng.log_uniform(1e-3, 1e3),
            view: rng.log_uniform(1e-3, 1e3),
        };
        chunk.place(CaseKind::Random, lobe, local, place);
    }
}

/// One sweep of [`SWEEP_LEN`] cases, angle = max · t³ for t uniform in [0, 1].
///
/// The cases are built in f32 so that the angle grows in the rounded inputs too: N = +y (in a
/// signed, permuted frame); Phong: L = (−a, b, 0), so that R = (a, b, 0) exactly, and V = R +
/// s·z with s = |R| tan α (past 90°, V = −R + s·z with s = |R| tan(180° − α)); Blinn-Phong:
/// L = (−a, b, −s) and V = (a, b, −s) with s = b tan θh, whose half vector ∝ (0, b, −s) lies
/// at θh from N and is found without rounding (the x components cancel exactly).
fn sweep(
    chunk: &mut Chunk,
    model: Model,
    shininess: f32,
    which: usize,
    axes: ([usize; 3], [f32; 3]),
) {
    let start = chunk.cases.len();
    let lobe = Lobe {
        model,
        shininess,
        normalized: false,
    };
    let (perm, signs) = axes;
    let normal = Vec3::Y;
    // Incidence 30° and 70° for Phong; L–V half-angles atan(0.5) and atan(2) for Blinn-Phong.
    let incidence = [30f64, 70.0][which % 2].to_radians();
    let (a, b) = match model {
        Model::Phong => (incidence.sin() as f32, incidence.cos() as f32),
        Model::BlinnPhong => ([0.5, 2.0][which % 2], 1.0),
    };
    let r = f64::from(a).hypot(f64::from(b));
    for i in 0..SWEEP_LEN {
        let t = i as f64 / (SWEEP_LEN - 1) as f64;
        let angle = max_angle(model) * t * t * t;
        let (light, view) = match model {
            Model::Phong => {
                let light = Vec3::new(-a, b, 0.0);
                let view = if angle < FRAC_PI_2 {
                    Vec3::new(a, b, (r * angle.tan()) as f32)
                } else {
                    Vec3::new(-a, -b, (r * (PI - angle).tan()) as f32)
                };
                (light, view)
            }
            Model::BlinnPhong => {
                if angle < FRAC_PI_2 {
                    let s = (f64::from(b) * angle.tan()) as f32;
                    (Vec3::new(-a, b, -s), Vec3::new(a, b, -s))
                } else {
                    (Vec3::new(-a, 0.0, -1.0), Vec3::new(a, 0.0, -1.0))
                }
            }
        };
        chunk.push(
            CaseKind::Sweep,
            lobe,
            permute(normal, perm, signs),
            permute(light, perm, signs),
            permute(view, perm, signs),
        );
    }
    chunk.sweeps.push(Sweep {
        model,
        shininess,
        range: start..chunk.cases.len(),
    });
}

/// The cases of one model × decade.
fn build_chunk(seed: u64, model: Model, index: usize, decade: &Decade) -> Chunk {
    let stream = (index as u64 + 1) * 2 + u64::from(model.gpu_id());
    let mut rng = Rng::new(seed ^ stream.wrapping_mul(0xD1B5_4A32_D192_ED03));
    let mut chunk = Chunk {
        cases: Vec::with_capacity(CASES_PER_ROW),
        kinds: Vec::with_capacity(CASES_PER_ROW),
        sweeps: Vec::new(),
    };
    let mut values = vec![decade.representative()];
    if decade.hi > 0.0 {
        if decade.lo == 0.0 {
            values.extend([f32::MIN_POSITIVE, 1e-20]);
        }
        while values.len() < BATTERY_VALUES + 1 {
            values.push(random_shininess(&mut rng, decade));
        }
    }
    for &shininess in &values {
        let lobe = Lobe {
            model,
            shininess,
            normalized: false,
        };
        edge_battery(&mut rng, &mut chunk, lobe);
        degenerate_battery(&mut rng, &mut chunk, lobe);
    }
    let rest = CASES_PER_ROW.saturating_sub(chunk.cases.len() + SWEEPS_PER_ROW * SWEEP_LEN);
    random_cases(&mut rng, &mut chunk, model, decade, rest);
    for which in 0..SWEEPS_PER_ROW {
        let axes = if which == 0 {
            ([0, 1, 2], [1.0; 3])
        } else {
            random_axes(&mut rng)
        };
        sweep(&mut chunk, model, decade.representative(), which, axes);
    }
    chunk
}

/// The probe's inputs, deterministic given `seed`: for each model and each of the 16 shininess
/// buckets of [`decades`], 32 000 cases (1 024 000 in all):
/// - the edge battery ([`CaseKind::AngleEdge`]) and the degenerate battery
///   ([`CaseKind::Degenerate`]) for the bucket's upper bound (0, 1e-7, 1e-6 … 1e7 exactly), 7
///   random log-uniform values inside it, and for "(0, 1e-7]" also `f32::MIN_POSITIVE` and 1e-20;
/// - random cases ([`CaseKind::Random`]), a quarter at the bucket's upper bound, the rest at
///   fresh log-uniform values inside it;
/// - two sweeps ([`Sweep`]) of 2000 cases at the bucket's upper bound.
///
/// About 5 % of the non-sweep cases ask for the normalized lobe. Generated per model × bucket in
/// parallel from independent splitmix64 streams, then concatenated in order.
#[must_use]
pub fn stability_cases(seed: u64) -> CaseSet {
    let all = decades();
    let jobs: Vec<(Model, usize)> = Model::ALL
        .iter()
        .flat_map(|&m| (0..all.len()).map(move |d| (m, d)))
        .collect();
    let chunks: Vec<Chunk> = jobs
        .par_iter()
        .map(|&(model, d)| build_chunk(seed, model, d, &all[d]))
        .collect();
    let mut set = CaseSet::default();
    for chunk in chunks {
        let offset = set.cases.len();
        set.cases.extend(chunk.cases);
        set.kinds.extend(chunk.kinds);
        set.sweeps.extend(chunk.sweeps.into_iter().map(|s| Sweep {
            range: s.range.start + offset..s.range.end + offset,
            ..s
        }));
    }
    set
}
