//! The plots beside the viewport as the user sees them: rendered by `egui_kittest` on its wgpu
//! renderer (lavapipe on CI) and read back as pixels.

use crate::common;

use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use specular_lab::analysis::falloff;
use specular_lab::app::SpecularApp;
use specular_lab::scene::model_colors::model_rgb;
use specular_lab::shading::Model;

const SIZE: egui::Vec2 = egui::vec2(1280.0, 800.0);

fn is_phong_orange(pixel: image::Rgba<u8>) -> bool {
    let [r, g, b] = model_rgb(Model::Phong);
    let close = |a: u8, b: u8| a.abs_diff(b) <= 40;
    close(pixel[0], r) && close(pixel[1], g) && close(pixel[2], b)
}

/// The angular plot's area: from below its title to above the profile plot's title, across
/// the plot panel.
fn angular_plot_rect(harness: &Harness<'_, SpecularApp>) -> egui::Rect {
    let title = harness.get_by_label_contains("Angle α").rect();
    let next = harness.get_by_label_contains("centre line").rect();
    egui::Rect::from_min_max(
        egui::pos2(title.min.x, title.max.y),
        egui::pos2(SIZE.x - 8.0, next.min.y),
    )
}

#[test]
fn phong_at_exponent_one_half_draws_no_wedge_beyond_the_cutoff() {
    let mut harness = common::app_harness(SIZE);
    harness.state_mut().scene.model = Model::Phong;
    harness.state_mut().scene.material.phong_shininess = 0.5;
    harness.run();
    let image = harness.render().expect("render");
    let plot = angular_plot_rect(&harness);
    // The x axis spans about 0°–180° across the plot (after the y-axis labels on the left): the
    // columns from 65% to 85% of the width lie well beyond the 90° cut-off, where the lobe is
    // 0. The lower half of the plot holds the curve there (the legend sits at the top).
    let ppp = harness.ctx.pixels_per_point();
    let px = |v: f32| (v * ppp).round() as u32;
    let (left, width) = (plot.min.x, plot.width());
    let columns = px(left + 0.65 * width)..px(left + 0.85 * width);
    let rows = px(plot.center().y)..px(plot.max.y);
    let tallest = columns
        .map(|x| {
            rows.clone()
                .filter(|&y| is_phong_orange(*image.get_pixel(x, y)))
                .count()
        })
        .max()
        .unwrap_or(0);
    // The zero line is 3.5 points wide; anything taller is a filled area over zeros.
    let limit = px(6.0) as usize;
    assert!(
        tallest <= limit,
        "a column beyond 90° has {tallest} orange pixels (at most {limit} for the zero line)"
    );
    assert!(tallest > 0, "the zero line beyond the cut-off is drawn");
}

#[test]
fn a_light_below_the_floor_is_explained_in_the_plots_and_the_viewport() {
    let mut harness = common::app_harness(SIZE);
    harness.state_mut().scene.light.position.y = -1.0;
    harness.run();
    let explanation = "The light is at or below the floor";
    // The profile plot, the polar plot and the viewport each say it.
    let lines = harness.get_all_by_label_contains(explanation).count();
    assert_eq!(lines, 3, "{lines} explanations");
    assert!(
        harness.query_by_label_contains("light at 90.0°").is_none(),
        "the polar title names an angle that does not exist"
    );
}

#[test]
fn a_light_beyond_the_floor_says_why_the_profile_is_empty() {
    let mut harness = common::app_harness(SIZE);
    let size = harness.state().scene.floor.size;
    // Beside the floor, across the profile's line (it runs along the camera's view, −z): the
    // line through the light's foot point misses the floor.
    harness.state_mut().scene.light.position.x = size;
    harness.run();
    harness.get_by_label_contains("beyond the floor's edge");
}

/// The rects of every widget labelled `label`.
fn label_rects(harness: &Harness<'_, SpecularApp>, label: &str) -> Vec<egui::Rect> {
    harness.get_all_by_label(label).map(|n| n.rect()).collect()
}

#[test]
fn legends_lie_outside_the_plots_data_with_a_point_inspected() {
    let mut harness = common::app_harness(egui::vec2(1280.0, 800.0));
    harness.run();
    let viewport = harness.state().viewport().expect("viewport").rect();
    common::click_at(
        &mut harness,
        viewport.center() + egui::vec2(0.12 * viewport.width(), 0.3 * viewport.height()),
    );
    assert!(harness.state().inspector.point.is_some());
    for (plot, labels) in [
        (
            specular_lab::app::ANGULAR_PLOT,
            &["Phong cut-off (90°)", "inspected (Phong)"][..],
        ),
        (
            specular_lab::app::PROFILE_PLOT,
            &["light's foot point", "inspected (Blinn-Phong)"][..],
        ),
        (specular_lab::app::POLAR_PLOT, &["mirror direction"][..]),
    ] {
        let frame = common::plot_frame(&harness.ctx, plot);
        for label in labels {
            let rects = label_rects(&harness, label);
            assert!(!rects.is_empty(), "{plot}: no legend entry {label}");
            for rect in rects {
                assert!(
                    !rect.intersects(frame),
                    "{plot}: legend entry {label} {rect:?} over the data {frame:?}"
                );
            }
        }
    }
}

#[test]
fn the_report_plots_legend_is_outside_its_data_and_its_log_axis_has_several_labels() {
    let harness = crate::shots::harness_on_the_fixed_report();
    let frame = common::plot_frame(&harness.ctx, specular_lab::app::REPORT_PLOT);
    let report = crate::shots::fixed_report();
    assert!(!report.variants.is_empty(), "the fixed report has variants");
    let picker = harness.get_by_label("Show in the viewport:").rect();
    for v in &report.variants {
        // The variant's name is in the picker and the table too: none of them over the data.
        // The legend's entry is the one between the picker's row and the frame (the table lies
        // below the plot): each variant has one.
        let rects = label_rects(&harness, &v.name);
        assert!(
            rects
                .iter()
                .any(|r| r.top() >= picker.bottom() && r.bottom() <= frame.top()),
            "no legend entry {} between the picker {picker:?} and the frame {frame:?}: {rects:?}",
            v.name
        );
        for rect in rects {
            assert!(
                !rect.intersects(frame),
                "{} at {rect:?} over the data {frame:?}",
                v.name
            );
        }
    }
    // The x axis' tick labels: painted text just below the frame, across it.
    let ticks: Vec<String> = common::painted_texts(harness.output())
        .into_iter()
        .filter(|(r, _)| {
            r.center().y > frame.bottom()
                && r.center().y < frame.bottom() + 20.0
                && r.center().x >= frame.left()
                && r.center().x <= frame.right()
        })
        .map(|(_, t)| t)
        .collect();
    eprintln!("x tick labels: {ticks:?}");
    // The fixed report spans 5.9 to 106 ms: 10, 20, 50 and 100 at least.
    assert!(ticks.len() >= 4, "{ticks:?}");
    for t in ["10", "20", "50", "100"] {
        assert!(ticks.iter().any(|x| x == t), "{t} missing in {ticks:?}");
    }
}

/// The points of the lines painted in `colour` over `frame` in the last frame: what egui was
/// handed to draw the curves of that colour there.
fn line_points_over(output: &egui::FullOutput, frame: egui::Rect, colour: egui::Color32) -> usize {
    common::frame_shapes(output)
        .into_iter()
        .filter_map(|s| match s {
            egui::Shape::Path(path)
                if path.stroke.color == egui::epaint::ColorMode::Solid(colour)
                    && egui::Rect::from_points(&path.points).intersects(frame) =>
            {
                Some(path.points.len())
            }
            _ => None,
        })
        .sum()
}

fn phong_colour() -> egui::Color32 {
    let [r, g, b] = model_rgb(Model::Phong);
    egui::Color32::from_rgb(r, g, b)
}

#[test]
fn a_falloff_curve_is_handed_to_egui_at_most_two_points_a_pixel_column() {
    for (n, log_y) in [(32.0, false), (0.5, false), (1e7, false), (1e7, true)] {
        let mut harness = common::app_harness(SIZE);
        harness.state_mut().scene.material.phong_shininess = n;
        harness.state_mut().plots.log_y = log_y;
        harness.run();
        let frame = common::plot_frame(&harness.ctx, specular_lab::app::ANGULAR_PLOT);
        let columns = (frame.width() * harness.ctx.pixels_per_point()).ceil() as usize;
        let drawn = line_points_over(harness.output(), frame, phong_colour());
        eprintln!(
            "Phong n = {n}, log y {log_y}: {drawn} points over {columns} pixel columns \
             (the curve has up to {})",
            specular_lab::analysis::PLOT_POINTS
        );
        // Phong's lobe falls monotonically to 0 at 90° and stays 0: each column's first and
        // last points are its extremes. Two a column, and the ones either side of the range.
        assert!(
            drawn <= 2 * columns + 4,
            "n = {n}, log y {log_y}: {drawn} points for {columns} columns"
        );
        assert!(
            drawn >= columns / 2,
            "n = {n}: {drawn} points, the curve is drawn"
        );
    }
}

/// The hover readout's lines (α, then each curve's value) when the pointer is at `fraction`
/// of the angular plot's width, halfway down.
fn hover_readout(harness: &mut Harness<'_, SpecularApp>, fraction: f32) -> (f32, Vec<String>) {
    let frame = common::plot_frame(&harness.ctx, specular_lab::app::ANGULAR_PLOT);
    let at = egui::pos2(frame.left() + fraction * frame.width(), frame.center().y);
    harness.hover_at(at);
    harness.run();
    let text = harness
        .get_by_label_contains("α =")
        .accesskit_node()
        // A label's text is its node's value.
        .value()
        .expect("the readout's text");
    (at.x, text.lines().map(str::to_owned).collect())
}

#[test]
fn the_hover_readout_reads_the_full_resolution_curve() {
    let mut harness = common::app_harness(SIZE);
    harness.state_mut().scene.material.phong_shininess = 8.0;
    harness.run();
    let frame = common::plot_frame(&harness.ctx, specular_lab::app::ANGULAR_PLOT);
    let bounds = *egui_plot::PlotMemory::load(
        &harness.ctx,
        egui::Id::unique(specular_lab::app::ANGULAR_PLOT),
    )
    .expect("the plot was shown")
    .transform()
    .bounds();
    let degrees_a_column =
        bounds.width() / f64::from(frame.width() * harness.ctx.pixels_per_point());
    for fraction in [0.2, 0.37, 0.49] {
        let (x, lines) = hover_readout(&mut harness, fraction);
        let number = |line: &str, prefix: &str| -> f64 {
            line.strip_prefix(prefix)
                .and_then(|v| v.trim_end_matches('°').trim().parse().ok())
                .unwrap_or_else(|| panic!("{line:?} is not {prefix}…"))
        };
        eprintln!("readout at {fraction}: {lines:?}");
        let alpha = number(&lines[0], "α =");
        // The readout's α is that of the point under the pointer, within a column of it: no
        // coarser than the pixels.
        let pointer =
            bounds.min()[0] + f64::from((x - frame.left()) / frame.width()) * bounds.width();
        assert!(
            (alpha - pointer).abs() <= 2.0 * degrees_a_column + 1e-3,
            "at {fraction}: α {alpha} for the pointer at {pointer}"
        );
        // Phong's value is the mirror's at that α (to the readout's rounding of α), not a
        // decimated point's.
        let phong = number(&lines[1], "Phong");
        let mirror = |a: f64| falloff::angular_value(Model::Phong, a, 8.0, false);
        let (lo, hi) = (mirror(alpha + 5e-4), mirror(alpha - 5e-4));
        assert!(
            phong >= lo - 1e-5 && phong <= hi + 1e-5,
            "at α {alpha}: readout {phong}, the mirror {lo}..{hi}"
        );
    }
}

#[test]
fn a_zoomed_in_falloff_plot_gets_its_detail_back() {
    let mut harness = common::app_harness(SIZE);
    harness.state_mut().scene.material.phong_shininess = 32.0;
    harness.run();
    let id = egui::Id::unique(specular_lab::app::ANGULAR_PLOT);
    let frame = common::plot_frame(&harness.ctx, specular_lab::app::ANGULAR_PLOT);
    let whole = line_points_over(harness.output(), frame, phong_colour());
    // Zoomed in to 0°–20° as a wheel or a drag leaves it: the bounds set, auto-bounds off.
    let mut memory = egui_plot::PlotMemory::load(&harness.ctx, id).expect("the plot was shown");
    let y = memory.bounds().range_y();
    memory.set_bounds(egui_plot::PlotBounds::from_min_max(
        [0.0, *y.start()],
        [20.0, *y.end()],
    ));
    memory.auto_bounds = false.into();
    memory.store(&harness.ctx, id);
    harness.run();
    let zoomed = line_points_over(harness.output(), frame, phong_colour());
    let columns = (frame.width() * harness.ctx.pixels_per_point()).ceil() as usize;
    eprintln!("Phong 32: {whole} points over 0°–180°, {zoomed} over 0°–20°");
    // Over 0°–180°, the 20° had at most a ninth of the columns and two points each; now they
    // have all the columns.
    let unzoomed = 2 * (columns / 9 + 1) + 4;
    assert!(
        zoomed > 3 * unzoomed,
        "{zoomed} points zoomed in, at most {unzoomed} over 0°–20° before"
    );
    assert!(
        zoomed <= 2 * columns + 4,
        "{zoomed} points for {columns} columns"
    );
}
