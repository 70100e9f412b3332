//! The point inspector picks with the renderer's own camera math: a picked pixel's values are
//! the reference renderer's at that pixel.

use crate::common::chapter_scene;
use specular_lab::analysis::inspector::inspect;
use specular_lab::app::pick;
use specular_lab::cpu::reference::render_reference;
use specular_lab::scene::{Scene, View, ViewMode};
use specular_lab::shading::Model;

const W: u32 = 200;
const H: u32 = 150;

#[test]
fn a_picked_pixel_has_the_reference_values_of_that_pixel() {
    let mut checked = 0;
    for model in Model::ALL {
        let scene = Scene {
            model,
            ..chapter_scene()
        };
        let reference = render_reference(&scene, None, W, H, 1);
        for (px, py) in [(100, 120), (30, 80), (180, 140), (100, 76), (5, 149)] {
            let i = (py * W + px) as usize;
            // Pixel centres are at +0.5, as the rasterizer samples them.
            let point = pick(&scene, [W, H], [f64::from(px) + 0.5, f64::from(py) + 0.5]);
            assert_eq!(point.is_some(), reference.floor[i], "pixel ({px}, {py})");
            let Some(point) = point else { continue };
            let inspection = inspect(&scene, point);
            let value = match model {
                Model::Phong => inspection.phong,
                Model::BlinnPhong => inspection.blinn_phong,
            };
            assert!(
                (value - reference.specular[i]).abs() < 1e-12,
                "{model:?} ({px}, {py}): inspector {value}, reference {}",
                reference.specular[i]
            );
            checked += 1;
        }
    }
    assert!(checked >= 6, "only {checked} pixels were on the floor");
}

#[test]
fn side_by_side_picks_in_each_half_with_its_own_view() {
    let mut scene = chapter_scene();
    scene.view.mode = ViewMode::SideBySide;
    let half = Scene {
        view: View::default(),
        ..scene.clone()
    };
    // The same pixel of each half is the same floor point.
    let left = pick(&scene, [2 * W, H], [100.5, 120.5]).expect("on the floor");
    let right = pick(&scene, [2 * W, H], [f64::from(W) + 100.5, 120.5]).expect("on the floor");
    let single = pick(&half, [W, H], [100.5, 120.5]).expect("on the floor");
    assert!((left - single).length() < 1e-12 && (right - single).length() < 1e-12);
}
