//! Named scenes: the figures of the chapter, ready to load by name.
//!
//! Each preset is also shipped as `assets/scenes/<name>.toml`, written by `scene_io` (which
//! builds on this layer, never the reverse); a test holds the files and the code together.

use glam::Vec3;

use crate::scene::{Scene, ViewMode};
use crate::shading::Model;

/// A named scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Preset {
    /// The name to load it by (also its file name, without `.toml`).
    pub name: &'static str,
    /// A one-line title.
    pub title: &'static str,
    /// What it shows and why its numbers are what they are.
    pub description: &'static str,
}

/// Every preset, in the order the tool lists them.
pub const PRESETS: &[Preset] = &[
    Preset {
        name: "chapter-default",
        title: "The chapter's demo",
        description: "The defaults of the LearnOpenGL \"Advanced Lighting\" demo: light at the \
                      origin half a unit above the floor, camera at (0, 0, 3) looking along -z, \
                      Phong with exponent 8 and Blinn-Phong with exponent 32, single view \
                      shaded by Phong.",
    },
    Preset {
        name: "cutoff",
        title: "Phong's hard cut-off at exponent 1",
        description: "The chapter's first figure: Phong at exponent 1.0, where the lobe is so \
                      wide that its cut-off at V·R = 0 (the angle between the view and the \
                      reflection passing 90°) shows as a hard edge. The lobe itself falls to 0 \
                      continuously; the edge looks hard where the directions turn fastest, \
                      which is right at the foot of a low light. So the light hangs 2 cm above \
                      the floor, and a low camera 1 unit away, looking along the floor with a \
                      slight tilt down at the light, sees a bright lobe in front of the light \
                      that stops dead just behind it: the value drops from over 0.4 to exactly \
                      0 within a centimetre. Specular strength 1 lets the lobe outshine the \
                      diffuse spot under the light; the light marker is off because it would \
                      cover the edge. Blinn-Phong is also at exponent 1: press B to see the \
                      same exponent without the edge.",
    },
    Preset {
        name: "shininess-0.5",
        title: "Both models at exponent 0.5, side by side",
        description: "The chapter's comparison at a very low exponent: Phong (left) cuts off \
                      where the angle to the reflection passes 90°, Blinn-Phong (right) stays \
                      smooth to grazing angles. Otherwise the chapter's demo.",
    },
    Preset {
        name: "phong8-vs-blinn32",
        title: "Phong 8 against Blinn-Phong 32, side by side",
        description: "The chapter's rule of thumb: a Blinn-Phong exponent 2 to 4 times the Phong \
                      one gives a similar highlight. The chapter's demo with both models shown.",
    },
];

/// The preset called `name`, if there is one.
#[must_use]
pub fn preset(name: &str) -> Option<&'static Preset> {
    PRESETS.iter().find(|p| p.name == name)
}

/// The scene of the preset called `name`, if there is one.
#[must_use]
pub fn preset_scene(name: &str) -> Option<Scene> {
    let mut scene = Scene::default();
    match name {
        "chapter-default" => {}
        "cutoff" => {
            scene.model = Model::Phong;
            scene.view.mode = ViewMode::Single;
            scene.material.phong_shininess = 1.0;
            scene.material.blinn_phong_shininess = 1.0;
            scene.material.specular_strength = 1.0;
            // 2 cm above the floor (at y = −0.5).
            scene.light.position = Vec3::new(0.0, -0.48, 0.0);
            // 30 cm above the floor, 1 unit in front of the light, tilted down toward it.
            scene.camera.position = Vec3::new(0.0, -0.2, 1.0);
            scene.camera.pitch_deg = -15.0;
            scene.show_light_marker = false;
        }
        "shininess-0.5" => {
            scene.material.phong_shininess = 0.5;
            scene.material.blinn_phong_shininess = 0.5;
            scene.view.mode = ViewMode::SideBySide;
        }
        "phong8-vs-blinn32" => {
            scene.material.phong_shininess = 8.0;
            scene.material.blinn_phong_shininess = 32.0;
            scene.view.mode = ViewMode::SideBySide;
        }
        _ => return None,
    }
    Some(scene)
}

/// The preset names, comma separated.
#[must_use]
pub fn preset_names() -> String {
    PRESETS
        .iter()
        .map(|p| p.name)
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    #![allow(clippy::float_cmp)]

    use glam::{DVec3, DVec4};

    use super::*;
    use crate::shading::light_terms;

    #[test]
    fn every_preset_has_a_valid_scene_and_every_scene_a_preset() {
        for p in PRESETS {
            let scene = preset_scene(p.name).expect(p.name);
            scene.validate().expect(p.name);
            assert!(!p.title.is_empty() && !p.description.is_empty());
        }
        assert!(preset_scene("no-such-preset").is_none());
        let mut names: Vec<_> = PRESETS.iter().map(|p| p.name).collect();
        // dedup only drops neighbours: sort first so that any repeated name goes.
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), PRESETS.len());
    }

    #[test]
    fn presets_are_the_chapters_figures() {
        let d = preset_scene("chapter-default").expect("preset");
        assert_eq!(d, Scene::default());
        assert_eq!(d.material.phong_shininess, 8.0);
        assert_eq!(d.material.blinn_phong_shininess, 32.0);
        assert_eq!((d.model, d.view.mode), (Model::Phong, ViewMode::Single));
        let c = preset_scene("cutoff").expect("preset");
        assert_eq!((c.model, c.view.mode), (Model::Phong, ViewMode::Single));
        assert_eq!(c.material.phong_shininess, 1.0);
        let h = preset_scene("shininess-0.5").expect("preset");
        assert_eq!(h.view.mode, ViewMode::SideBySide);
        assert_eq!(
            (h.material.phong_shininess, h.material.blinn_phong_shininess),
            (0.5, 0.5)
        );
        let v = preset_scene("phong8-vs-blinn32").expect("preset");
        assert_eq!(v.view.mode, ViewMode::SideBySide);
        assert_eq!(
            (v.material.phong_shininess, v.material.blinn_phong_shininess),
            (8.0, 32.0)
        );
    }

    /// Whether floor point `p` is inside the view of `scene` at aspect 1 (so at any wider one).
    fn visible(scene: &Scene, p: DVec3) -> bool {
        let clip = scene.camera.view_projection_f64(1.0) * DVec4::new(p.x, p.y, p.z, 1.0);
        if clip.w <= 0.0 {
            return false;
        }
        let ndc = clip / clip.w;
        ndc.x.abs() <= 1.0 && ndc.y.abs() <= 1.0 && (0.0..=1.0).contains(&ndc.z)
    }

    #[test]
    fn the_cutoff_preset_shows_a_hard_edge_on_the_visible_floor() {
        let scene = preset_scene("cutoff").expect("preset");
        let light = scene.light.position.as_dvec3();
        let eye = scene.camera.position.as_dvec3();
        let n = f64::from(scene.material.phong_shininess);
        let spec =
            |p: DVec3| light_terms(DVec3::Y, light - p, eye - p, Model::Phong, n, false).specular;
        let y = f64::from(scene.floor.height);
        let neighbours: Vec<DVec3> = (0..16)
            .map(|k| {
                let a = f64::from(k) * std::f64::consts::TAU / 16.0;
                DVec3::new(a.cos(), 0.0, a.sin()) * 0.0099
            })
            .collect();
        // A 2 mm grid over 20 cm around the light's foot.
        let mut edge_points = 0;
        let mut brightest = 0.0_f64;
        for i in -50..=50 {
            for k in -50..=50 {
                let p = DVec3::new(
                    light.x + f64::from(i) * 0.002,
                    y,
                    light.z + f64::from(k) * 0.002,
                );
                let s = spec(p);
                if s <= 0.2 || !visible(&scene, p) {
                    continue;
                }
                if neighbours
                    .iter()
                    .any(|d| visible(&scene, p + *d) && spec(p + *d) == 0.0)
                {
                    edge_points += 1;
                    brightest = brightest.max(s);
                }
            }
        }
        assert!(edge_points >= 10, "{edge_points} edge points");
        assert!(brightest > 0.4, "brightest next to the edge: {brightest}");
    }
}
