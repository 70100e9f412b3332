//! The point inspector: pick a floor point under the cursor and take its shading apart into the
//! vectors and angles of both models, in f64. Pure math, no UI types.

use glam::DVec3;

use crate::cpu::reference::Rays;
use crate::scene::Scene;
use crate::shading::{self, Model};

/// Everything the inspector shows about one floor point.
///
/// The directions are unit vectors, or zero where undefined (the light or the eye at the point).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inspection {
    /// The inspected point.
    pub point: DVec3,
    /// The surface normal N (+y, the floor's).
    pub n: DVec3,
    /// The direction L from the point to the light.
    pub l: DVec3,
    /// The direction V from the point to the eye.
    pub v: DVec3,
    /// The mirror direction R of L about N: 2(N·L)N − L.
    pub r: DVec3,
    /// The half vector H = normalize(L + V).
    pub h: DVec3,
    /// The angle between V and R in degrees (Phong's angle); NaN where V or R is zero.
    pub alpha_deg: f64,
    /// The angle between N and H in degrees (Blinn-Phong's angle); NaN where H is zero.
    pub theta_h_deg: f64,
    /// `specular_strength` × the Phong specular factor at the point, with the material's Phong
    /// exponent and normalization flag, by [`shading::light_terms`].
    pub phong: f64,
    /// `specular_strength` × the Blinn-Phong specular factor, likewise.
    pub blinn_phong: f64,
    /// N, L, V, R and H, in that order, projected onto the plane spanned by N and L, as
    /// coordinates `[along e1, along e2]` in the orthonormal basis e1 = N, e2 = the component of
    /// L orthogonal to N, normalized. Where L is parallel to N (or zero) e2 comes from V
    /// instead, and where V is too, e2 = +x. So N is `[1, 0]`, L has a non-negative second
    /// coordinate and R mirrors it; a vector lying in the plane keeps its length. To draw the
    /// diagram with the normal pointing up, plot `(c[1], c[0])`.
    pub in_plane: [[f64; 2]; 5],
}

/// The floor point seen at pixel coordinate `pixel` (x to the right, y down, pixel centres at
/// +0.5) of a `width` × `height` view of `scene`, or None where the floor does not cover it.
///
/// The camera math is the renderers': [`Rays::hit_plane`] on the floor plane, then the same
/// check against the floor's square as the reference renderer. None also for a target with no
/// pixels and for a non-finite coordinate.
#[must_use]
pub fn pick_floor(scene: &Scene, width: u32, height: u32, pixel: [f64; 2]) -> Option<DVec3> {
    if width == 0 || height == 0 || !pixel.iter().all(|c| c.is_finite()) {
        return None;
    }
    let floor = &scene.floor;
    let p =
        Rays::new(scene, width, height).hit_plane(pixel[0], pixel[1], f64::from(floor.height))?;
    let half = 0.5 * f64::from(floor.size);
    (p.x.abs() <= half && p.z.abs() <= half).then_some(p)
}

/// The pixel coordinate (x to the right, y down, as [`pick_floor`] takes it) where `point`
/// appears in a `width` × `height` view of `scene`: the renderer's own camera
/// (`Camera::view_projection_f64`, the matrix the GPU gets in f32), so that a picked point maps
/// back onto the pixel it was picked at. None for a point behind the eye, a target with no
/// pixels, or a non-finite result.
#[must_use]
pub fn project_to_pixel(scene: &Scene, width: u32, height: u32, point: DVec3) -> Option<[f64; 2]> {
    if width == 0 || height == 0 {
        return None;
    }
    let aspect = f64::from(width) / f64::from(height);
    let clip = scene.camera.view_projection_f64(aspect) * point.extend(1.0);
    if clip.w <= 0.0 {
        return None;
    }
    let ndc = clip.truncate() / clip.w;
    let pixel = [
        (ndc.x + 1.0) * 0.5 * f64::from(width),
        (1.0 - ndc.y) * 0.5 * f64::from(height),
    ];
    pixel.iter().all(|c| c.is_finite()).then_some(pixel)
}

/// The angle between `a` and `b` in degrees, as atan2(|a × b|, a·b), which stays accurate near 0
/// and 180° where acos of the dot product loses its digits; NaN if either is zero.
fn angle_deg(a: DVec3, b: DVec3) -> f64 {
    if a == DVec3::ZERO || b == DVec3::ZERO {
        return f64::NAN;
    }
    a.cross(b).length().atan2(a.dot(b)).to_degrees()
}

/// The in-plane basis vector e2: the component of L orthogonal to N, else V's, else +x (the
/// floor's N is +y, so +x is orthogonal to it).
fn second_axis(n: DVec3, l: DVec3, v: DVec3) -> DVec3 {
    [l, v]
        .into_iter()
        .map(|u| shading::unit_or_zero(u - u.dot(n) * n))
        .find(|&e| e != DVec3::ZERO)
        .unwrap_or(DVec3::X)
}

/// Takes the shading of `scene` at `point` apart (see [`Inspection`]).
///
/// The point is used as given (it need not lie on the floor); the normal is the floor's, +y.
/// Both models are evaluated whatever model the scene shades with, each with its own exponent.
#[must_use]
pub fn inspect(scene: &Scene, point: DVec3) -> Inspection {
    let to_light = scene.light.position.as_dvec3() - point;
    let to_view = scene.camera.position.as_dvec3() - point;
    let n = DVec3::Y;
    let l = shading::unit_or_zero(to_light);
    let v = shading::unit_or_zero(to_view);
    let r = 2.0 * n.dot(l) * n - l;
    let h = shading::unit_or_zero(l + v);
    let material = &scene.material;
    let strength = f64::from(material.specular_strength);
    let specular = |model: Model| {
        let shininess = f64::from(material.shininess(model));
        strength
            * shading::light_terms(n, to_light, to_view, model, shininess, material.normalized)
                .specular
    };
    let e2 = second_axis(n, l, v);
    let project = |u: DVec3| [u.dot(n), u.dot(e2)];
    Inspection {
        point,
        n,
        l,
        v,
        r,
        h,
        alpha_deg: angle_deg(v, r),
        theta_h_deg: angle_deg(n, h),
        phong: specular(Model::Phong),
        blinn_phong: specular(Model::BlinnPhong),
        in_plane: [n, l, v, r, h].map(project),
    }
}

/// The signed distance along the floor-profile line of `point`'s orthogonal projection onto it:
/// the x coordinate at which [`crate::analysis::profile::floor_profile`] plots that point.
///
/// The line is `floor_profile`'s: in the floor plane, through the light's foot point
/// (light.x, light.z), along the camera's viewing direction projected onto the floor (+x when
/// the camera looks straight down), positive in that direction. Its definition is replicated
/// here, as `falloff` does not expose it. Heights do not matter: the line is horizontal.
#[must_use]
pub fn profile_coordinate(scene: &Scene, point: DVec3) -> f64 {
    let light = scene.light.position.as_dvec3();
    let dir = crate::analysis::profile::profile_direction(&scene.camera);
    (point.x - light.x) * dir.x + (point.z - light.z) * dir.z
}

#[cfg(test)]
mod tests {
    #![allow(clippy::float_cmp)]

    use super::*;

    use crate::analysis::matching::mirror_point;
    use crate::analysis::profile;

    const WIDTH: u32 = 800;
    const HEIGHT: u32 = 600;

    // The default camera's ray through pixel coordinate (x, y) meets the floor plane where a
    // pinhole camera at the eye, looking along −z with the scene's vertical field of view, says.
    fn analytic_hit(scene: &Scene, x: f64, y: f64) -> DVec3 {
        let eye = scene.camera.position.as_dvec3();
        let tan = (0.5 * f64::from(scene.camera.fov_y_deg)).to_radians().tan();
        let aspect = f64::from(WIDTH) / f64::from(HEIGHT);
        let ndc_x = 2.0 * x / f64::from(WIDTH) - 1.0;
        let ndc_y = 1.0 - 2.0 * y / f64::from(HEIGHT);
        let dir = DVec3::new(ndc_x * tan * aspect, ndc_y * tan, -1.0);
        let t = (f64::from(scene.floor.height) - eye.y) / dir.y;
        eye + t * dir
    }

    fn length(c: [f64; 2]) -> f64 {
        c[0].hypot(c[1])
    }

    #[test]
    fn picking_matches_the_analytic_ray_plane_intersection() {
        let scene = Scene::default();
        // The centre ray runs horizontally and misses the floor.
        let centre = [0.5 * f64::from(WIDTH), 0.5 * f64::from(HEIGHT)];
        assert_eq!(pick_floor(&scene, WIDTH, HEIGHT, centre), None);
        for pixel in [[400.5, 450.5], [200.5, 450.5], [799.5, 599.5], [0.5, 400.5]] {
            let picked = pick_floor(&scene, WIDTH, HEIGHT, pixel).expect("on the floor");
            let expected = analytic_hit(&scene, pixel[0], pixel[1]);
            assert!(
                (picked - expected).length() < 1e-9,
                "{pixel:?}: {picked} vs {expected}"
            );
            assert!((picked.y + 0.5).abs() < 1e-12);
        }
        // Half-way down the view, in the middle: 1/tan(22.5°) ahead of the eye.
        let p = pick_floor(&scene, WIDTH, HEIGHT, [400.0, 450.0]).expect("on the floor");
        let ahead = 1.0 / 22.5f64.to_radians().tan();
        assert!(
            (p - DVec3::new(0.0, -0.5, 3.0 - ahead)).length() < 1e-9,
            "{p}"
        );
    }

    #[test]
    fn picking_off_the_floor_gives_none() {
        let scene = Scene::default();
        // Above the horizon.
        assert_eq!(pick_floor(&scene, WIDTH, HEIGHT, [400.5, 100.5]), None);
        // Below the horizon, but the plane is hit 15 m ahead: beyond the floor's edge at z = −10.
        let tan = 22.5f64.to_radians().tan();
        let y = 300.0 * (1.0 + 0.5 / (15.0 * tan));
        let rays = Rays::new(&scene, WIDTH, HEIGHT);
        let plane_hit = rays.hit_plane(400.0, y, -0.5).expect("the plane is hit");
        assert!(plane_hit.z < -10.0, "{plane_hit}");
        assert_eq!(pick_floor(&scene, WIDTH, HEIGHT, [400.0, y]), None);
        assert_eq!(pick_floor(&scene, 0, HEIGHT, [0.5, 0.5]), None);
        assert_eq!(pick_floor(&scene, WIDTH, HEIGHT, [f64::NAN, 450.0]), None);
    }

    #[test]
    fn at_the_mirror_point_both_lobes_peak() {
        let scene = Scene::default();
        let p = mirror_point(&scene).expect("light and eye above the floor");
        let i = inspect(&scene, p);
        assert!(i.alpha_deg.abs() < 1e-6, "{i:?}");
        assert!(i.theta_h_deg.abs() < 1e-6, "{i:?}");
        let strength = f64::from(scene.material.specular_strength);
        assert!((i.phong - strength).abs() < 1e-12, "{i:?}");
        assert!((i.blinn_phong - strength).abs() < 1e-12, "{i:?}");
        assert!((i.r - i.v).length() < 1e-12 && (i.h - i.n).length() < 1e-12);
        assert_eq!(i.point, p);
    }

    #[test]
    fn angles_and_values_agree_with_the_shading_mirror() {
        let mut scene = Scene::default();
        scene.light.position = glam::Vec3::new(0.3, 1.0, -0.4);
        scene.material.normalized = true;
        let p = DVec3::new(1.0, -0.5, 0.5);
        let i = inspect(&scene, p);
        // Phong's cosine is cos α and Blinn-Phong's cos θh.
        let shininess = f64::from(scene.material.phong_shininess);
        let phong = shading::normalization_factor(Model::Phong, shininess)
            * i.alpha_deg.to_radians().cos().powf(shininess);
        let strength = f64::from(scene.material.specular_strength);
        assert!((i.phong - strength * phong).abs() < 1e-12, "{i:?}");
        let shininess = f64::from(scene.material.blinn_phong_shininess);
        let blinn = shading::normalization_factor(Model::BlinnPhong, shininess)
            * i.theta_h_deg.to_radians().cos().powf(shininess);
        assert!((i.blinn_phong - strength * blinn).abs() < 1e-12, "{i:?}");
        for u in [i.n, i.l, i.v, i.r, i.h] {
            assert!((u.length() - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn in_plane_vectors_keep_their_length_in_the_plane() {
        let scene = Scene::default();
        // The chapter's light, eye and these points all lie in the plane x = 0: every vector
        // lies in the plane of N and L.
        for z in [1.5, -2.0, 2.9, 5.0] {
            let i = inspect(&scene, DVec3::new(0.0, -0.5, z));
            for (k, c) in i.in_plane.iter().enumerate() {
                assert!((length(*c) - 1.0).abs() < 1e-12, "z={z} #{k}: {c:?}");
            }
            assert_eq!(i.in_plane[0], [1.0, 0.0]);
            assert!(i.in_plane[1][1] >= 0.0);
            // R is L mirrored about N.
            let [l, r] = [i.in_plane[1], i.in_plane[3]];
            assert!((l[0] - r[0]).abs() < 1e-12 && (l[1] + r[1]).abs() < 1e-12);
        }
        // Off the plane x = 0 the viewer leaves the plane of N and L: N, L and R still lie in it,
        // V and H are foreshortened.
        let i = inspect(&scene, DVec3::new(1.0, -0.5, 0.5));
        for k in [0, 1, 3] {
            assert!((length(i.in_plane[k]) - 1.0).abs() < 1e-12, "#{k}");
        }
        for k in [2, 4] {
            assert!(length(i.in_plane[k]) < 1.0 - 1e-6, "#{k}");
        }
    }

    #[test]
    fn light_straight_above_takes_the_plane_from_the_viewer() {
        let scene = Scene::default();
        // Directly below the light L ∥ N: the plane is the one of N and V.
        let i = inspect(&scene, DVec3::new(0.0, -0.5, 0.0));
        assert_eq!(i.in_plane[1], [1.0, 0.0]);
        assert!((length(i.in_plane[2]) - 1.0).abs() < 1e-12);
        assert!(i.in_plane[2][1] > 0.0);
        // The eye straight above the light as well: e2 falls back to +x.
        let mut scene = Scene::default();
        scene.camera.position = glam::Vec3::new(0.0, 3.0, 0.0);
        let i = inspect(&scene, DVec3::new(0.0, -0.5, 0.0));
        assert!(i.in_plane.iter().all(|c| c[1] == 0.0));
        assert!(i.alpha_deg.abs() < 1e-12 && i.theta_h_deg.abs() < 1e-12);
        // The light at the point: L is zero and α undefined.
        let i = inspect(&Scene::default(), DVec3::ZERO);
        assert_eq!(i.l, DVec3::ZERO);
        assert!(i.alpha_deg.is_nan());
        assert_eq!((i.phong, i.blinn_phong), (0.0, 0.0));
    }

    #[test]
    fn profile_coordinate_marks_the_floor_profile_peak() {
        let scene = Scene::default();
        let p = mirror_point(&scene).expect("light and eye above the floor");
        // The chapter's line is x = 0 along −z: s = −z.
        assert!((profile_coordinate(&scene, p) + 1.5).abs() < 1e-12);
        assert_eq!(profile_coordinate(&scene, DVec3::new(3.0, -0.5, -2.0)), 2.0);
        // The floor profile's brightest sample sits at the mirror point's coordinate.
        for model in Model::ALL {
            let curve = profile::floor_profile(&scene, model, 2000);
            let peak = curve
                .points
                .iter()
                .copied()
                .fold([f64::NAN, f64::NEG_INFINITY], |a, b| {
                    if b[1] > a[1] { b } else { a }
                });
            assert!(
                (peak[0] - profile_coordinate(&scene, p)).abs() < 1e-6,
                "{model:?}"
            );
        }
        // An oblique camera: the coordinate is the distance along the projected view direction.
        let mut scene = Scene::default();
        scene.camera.yaw_deg = 0.0;
        scene.camera.pitch_deg = -30.0;
        scene.light.position = glam::Vec3::new(1.0, 2.0, 1.0);
        let s = profile_coordinate(&scene, DVec3::new(4.0, -0.5, 7.0));
        assert!((s - 3.0).abs() < 1e-6, "{s}");
        // Straight down: the line runs along +x.
        scene.camera.pitch_deg = -90.0;
        assert_eq!(profile_coordinate(&scene, DVec3::new(4.0, -0.5, 7.0)), 3.0);
    }
}
