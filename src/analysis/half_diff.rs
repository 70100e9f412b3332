//! Rusinkiewicz's half/difference angles: a pair of directions (L, V) about the normal N = +Z
//! as the half vector's polar angle θh (and azimuth φh) and the light's angles (θd, φd) in the
//! half vector's own frame. An isotropic lobe does not depend on φh, so the BRDF image slice
//! holds it at 0 and one value of φd fixed (90° in BRDF Explorer and Burley's course notes).

use glam::DVec3;

/// A pair of directions in half/difference angles, in radians, with φh = 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfDiff {
    /// θh: the half vector's angle from the normal.
    pub theta_h: f64,
    /// θd: the light's angle from the half vector (the viewer's is the same).
    pub theta_d: f64,
    /// φd: the light's azimuth round the half vector, from the plane of N and H, in [0, 2π).
    pub phi_d: f64,
}

/// The half vector's frame at θh (φh = 0): `[x', y', H]`, x' in the plane of N and H.
fn half_frame(theta_h: f64, phi_h: f64) -> [DVec3; 3] {
    let (sin_t, cos_t) = theta_h.sin_cos();
    let (sin_p, cos_p) = phi_h.sin_cos();
    [
        DVec3::new(cos_t * cos_p, cos_t * sin_p, -sin_t),
        DVec3::new(-sin_p, cos_p, 0.0),
        DVec3::new(sin_t * cos_p, sin_t * sin_p, cos_t),
    ]
}

/// The unit (L, V) pair the angles stand for: H = (sin θh, 0, cos θh); in H's frame L is
/// (sin θd cos φd, sin θd sin φd, cos θd) and V is L mirrored about H.
#[must_use]
pub fn directions(angles: HalfDiff) -> [DVec3; 2] {
    let [x, y, h] = half_frame(angles.theta_h, 0.0);
    let (sin_d, cos_d) = angles.theta_d.sin_cos();
    let (sin_p, cos_p) = angles.phi_d.sin_cos();
    let across = sin_d * (cos_p * x + sin_p * y);
    [across + cos_d * h, cos_d * h - across]
}

/// The half/difference angles of the pair (L, V) (any lengths), the half vector's azimuth
/// rotated out; None when L or V is zero or L = −V (no half vector). Angles come from `atan2`
/// of both legs, never from `acos`, so that they keep their precision near 0 and 90°.
#[must_use]
pub fn half_diff(l: DVec3, v: DVec3) -> Option<HalfDiff> {
    let l = l.try_normalize()?;
    let v = v.try_normalize()?;
    let h = (l + v).try_normalize()?;
    let theta_h = h.x.hypot(h.y).atan2(h.z);
    let phi_h = h.y.atan2(h.x);
    let [x, y, h] = half_frame(theta_h, phi_h);
    let (lx, ly, lz) = (l.dot(x), l.dot(y), l.dot(h));
    Some(HalfDiff {
        theta_h,
        theta_d: lx.hypot(ly).atan2(lz),
        phi_d: ly.atan2(lx).rem_euclid(std::f64::consts::TAU),
    })
}
