//! `report`, `bench` and `render --no-marker` through the binary, at sizes small enough for a
//! software rasterizer, their output read back and checked field by field.

use crate::common::{specular_lab, stderr};
use specular_lab::experiments::report::{ReportOptions, reference_image, report_scene};
use specular_lab::gpu::FloorRenderer;
use specular_lab::gpu::floor::{RenderVariant, builtin_sides};
use specular_lab::scene::Scene;

/// The report's variants, in the order the README's example report lists them.
const VARIANTS: [&str; 11] = [
    "per-pixel (shipped)",
    "Gouraud 1×1",
    "Gouraud 4×4",
    "Gouraud 16×16",
    "Gouraud 64×64",
    "Gouraud 256×256",
    "supersampled 2×2",
    "supersampled 4×4",
    "MSAA 4×",
    "naive pow",
    "Schlick approx.",
];

fn number(record: &csv::StringRecord, headers: &csv::StringRecord, column: &str) -> f64 {
    let i = headers
        .iter()
        .position(|h| h == column)
        .unwrap_or_else(|| panic!("no column {column} in {headers:?}"));
    record[i]
        .parse()
        .unwrap_or_else(|e| panic!("{column} = {:?}: {e}", &record[i]))
}

#[test]
fn report_writes_a_csv_of_every_variant_with_finite_times_and_errors_and_its_chart() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = specular_lab(
        &["report", "--width", "64", "--height", "36", "--out", "out"],
        dir.path(),
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let folder = dir.path().join("out");
    let mut reader = csv::Reader::from_path(folder.join("report.csv")).expect("report.csv");
    let headers = reader.headers().expect("a header").clone();
    let rows: Vec<csv::StringRecord> = reader
        .records()
        .map(|r| r.expect("a well-formed row"))
        .collect();
    let names: Vec<&str> = rows.iter().map(|r| &r[0]).collect();
    assert_eq!(names, VARIANTS, "the variants, each once, in order");
    let method = headers
        .iter()
        .position(|h| h == "timing_method")
        .expect("a timing_method column");
    let pareto = headers
        .iter()
        .position(|h| h == "pareto")
        .expect("a pareto column");
    for row in &rows {
        let name = &row[0];
        let [median, min, max, wall] = ["median_ms", "min_ms", "max_ms", "wall_clock_median_ms"]
            .map(|c| number(row, &headers, c));
        for (what, t) in [
            ("median", median),
            ("min", min),
            ("max", max),
            ("wall", wall),
        ] {
            assert!(t.is_finite() && t > 0.0, "{name}: {what} {t} ms");
        }
        assert!(
            min <= median && median <= max,
            "{name}: {min} ≤ {median} ≤ {max}"
        );
        // `report` times 30 frames a variant unless told otherwise.
        let frames = headers.iter().position(|h| h == "frames").expect("frames");
        assert_eq!(row[frames].parse::<usize>(), Ok(30), "{name}");
        assert!(
            ["GPU timestamps", "wall clock"].contains(&&row[method]),
            "{name}: method {:?}",
            &row[method]
        );
        // Every variant differs from the supersampled reference somewhere (none is it), by at
        // most the full 8-bit range, and its largest difference is at least its RMSE.
        let (rmse, max_abs) = (
            number(row, &headers, "rmse"),
            number(row, &headers, "max_abs"),
        );
        assert!(rmse.is_finite() && rmse > 0.0, "{name}: rmse {rmse}");
        assert!(
            max_abs >= rmse && max_abs <= 255.0,
            "{name}: max {max_abs}, rmse {rmse}"
        );
        let share = number(row, &headers, "share_over_1_lsb");
        assert!((0.0..=1.0).contains(&share), "{name}: share {share}");
        assert!(["true", "false"].contains(&&row[pareto]), "{name}");
    }
    assert!(
        rows.iter().any(|r| &r[pareto] == "true"),
        "the Pareto front names at least one variant"
    );
    two_variants_errors_are_their_images(&rows, &headers);
    // The Markdown names every variant; the chart is a 900 × 600 PNG and an SVG.
    let markdown = std::fs::read_to_string(folder.join("report.md")).expect("report.md");
    for name in VARIANTS {
        assert!(markdown.contains(name), "report.md lacks {name}");
    }
    let png = image::open(folder.join("report.png")).expect("report.png decodes");
    assert_eq!((png.width(), png.height()), (900, 600));
    let svg = std::fs::read_to_string(folder.join("report.svg")).expect("report.svg");
    assert!(svg.contains("<svg"), "report.svg is no SVG");
}

/// Two variants' errors recomputed here from their images: each rendered by a headless renderer
/// of the same kind (the same renderer and scene on the same kind of adapter draw the same
/// pixels), against the f64 reference the report uses, over every RGB channel of the chapter's
/// scene at 64 × 36.
fn two_variants_errors_are_their_images(rows: &[csv::StringRecord], headers: &csv::StringRecord) {
    let scene = report_scene(&Scene::default());
    let samples = ReportOptions::default().reference_samples;
    let reference = reference_image(&scene, 64, 36, samples).expect("the reference");
    for (name, gouraud_quads) in [("per-pixel (shipped)", None), ("Gouraud 4×4", Some(4))] {
        let row = rows
            .iter()
            .find(|r| &r[0] == name)
            .expect("the variant's row");
        let mut renderer = FloorRenderer::new(crate::common::gpu());
        renderer.variant = RenderVariant {
            gouraud_quads,
            ..RenderVariant::default()
        };
        let image = renderer
            .render_image(crate::common::gpu(), &scene, builtin_sides(&scene), 64, 36)
            .expect("renders");
        let differences: Vec<f64> = image
            .pixels()
            .zip(&reference.color)
            .flat_map(|(p, want)| (0..3).map(move |k| f64::from(p[k]) - 255.0 * want[k]))
            .collect();
        let rmse =
            (differences.iter().map(|d| d * d).sum::<f64>() / differences.len() as f64).sqrt();
        let max_abs = differences.iter().fold(0.0_f64, |m, d| m.max(d.abs()));
        // The same sums in another order: equal to rounding.
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs().max(1.0);
        let (csv_rmse, csv_max) = (
            number(row, headers, "rmse"),
            number(row, headers, "max_abs"),
        );
        assert!(
            close(csv_rmse, rmse),
            "{name}: rmse {csv_rmse} in the CSV, {rmse} from its image"
        );
        assert!(
            close(csv_max, max_abs),
            "{name}: max_abs {csv_max} in the CSV, {max_abs} from its image"
        );
    }
}

/// Holds a printed `ratio` to the quotient of the printed `numerator` and `denominator`: all
/// three are printed to 3 decimals, so the ratio lies in the quotient's range over their
/// rounding (±0.0005 each), widened by its own. A ratio of a case with itself (1.0) fails
/// wherever the two medians differ by more than their rounding.
fn assert_quotient(ratio: f64, numerator: f64, denominator: f64, what: &str) {
    const HALF: f64 = 0.0005;
    assert!(denominator > HALF, "{what}: denominator {denominator}");
    let low = (numerator - HALF) / (denominator + HALF) - HALF;
    let high = (numerator + HALF) / (denominator - HALF) + HALF;
    assert!(
        (low..=high).contains(&ratio),
        "{what}{ratio}: not {numerator} / {denominator} (between {low} and {high})"
    );
}

/// The figures of every "median M ms (min A, max B, N frames)" in `text`: M, A, B and N.
fn frame_stats(text: &str) -> Vec<([f64; 3], usize)> {
    text.match_indices("median ")
        .filter_map(|(i, _)| {
            // Within its line: "Phong median of rounds …" is no frame-time figure.
            let rest = text[i + "median ".len()..].lines().next()?;
            let (median, rest) = rest.split_once(" ms (min ")?;
            let (min, rest) = rest.split_once(", max ")?;
            let (max, rest) = rest.split_once(", ")?;
            let (frames, _) = rest.split_once(" frames)")?;
            Some((
                [median, min, max].map(|s| s.parse().expect("a number")),
                frames.parse().expect("a frame count"),
            ))
        })
        .collect()
}

/// The number after `prefix` on the first line that has it.
fn figure_after(text: &str, prefix: &str) -> f64 {
    let i = text.find(prefix).unwrap_or_else(|| panic!("no {prefix:?}"));
    let rest = &text[i + prefix.len()..];
    let end = rest
        .find(|c: char| !(c.is_ascii_digit() || c == '.'))
        .unwrap_or(rest.len());
    rest[..end]
        .parse()
        .unwrap_or_else(|e| panic!("{prefix:?}: {:?}: {e}", &rest[..end]))
}

#[test]
fn bench_prints_every_section_and_each_ratio_is_its_two_medians() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = specular_lab(
        &[
            "bench",
            "--width",
            "64",
            "--height",
            "36",
            "--frames",
            "3",
            "--rounds",
            "1",
            // Section 6 has its own test (tests/drag_bench.rs).
            "--drag-seconds",
            "0",
        ],
        dir.path(),
    );
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    eprintln!("{text}");
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    for section in [
        "1. floor frame vs fill-limit pass at 64×36",
        "2. specialized vs all-features pipeline",
        "3. floor frame without vs with a depth buffer",
        "4. Phong vs Blinn-Phong at 64×36, 1 interleaved rounds",
        "5. start to first rendered frame",
        "6. interactive frame rate: skipped (--drag-seconds 0)",
        "7. 4K export",
    ] {
        assert!(text.contains(section), "no section {section:?}");
    }
    // Without a display the start-up section says why instead of timing nothing.
    assert_eq!(text.matches("skipped: no DISPLAY").count(), 1);
    // Sections 1-3 print two timings each (3 repeats section 1's floor frame), and the frame
    // times at 800×600 and 1920×1080 one each: eight, every one of 3 frames.
    let stats = frame_stats(&text);
    assert_eq!(stats.len(), 8, "{stats:?}");
    for &([median, min, max], frames) in &stats {
        assert!(
            min.is_finite() && min > 0.0 && min <= median && median <= max,
            "{min} ≤ {median} ≤ {max}"
        );
        assert_eq!(frames, 3);
    }
    // Each ratio is the quotient of its section's two printed GPU medians: floor / fill,
    // specialized / all-features, without / with.
    for (prefix, numerator, denominator) in [
        ("ratio floor / fill (medians): ", 1, 0),
        ("ratio specialized / all-features: ", 2, 3),
        ("ratio without / with: ", 4, 5),
    ] {
        let ratio = figure_after(&text, prefix);
        assert_quotient(
            ratio,
            stats[numerator].0[0],
            stats[denominator].0[0],
            prefix,
        );
    }
    for variant in ["textured: ", "untextured: "] {
        let line = text
            .lines()
            .find(|l| l.trim_start().starts_with(variant))
            .unwrap_or_else(|| panic!("no {variant} line"));
        let [phong, blinn_phong, ratio] =
            ["Phong median of rounds ", "ms, Blinn-Phong ", "/ Phong "]
                .map(|prefix| figure_after(line, prefix));
        assert!(phong > 0.0 && blinn_phong > 0.0, "{line}");
        // One round: the ratio is that round's Blinn-Phong over its Phong.
        assert_quotient(ratio, blinn_phong, phong, line);
    }
    // The 4K export wrote a file of a few MiB at least (3840 × 2160 × 4 bytes compress to more
    // than 100 KiB for the textured floor).
    let kib = figure_after(&text, ", file ");
    assert!(kib > 100.0, "the 4K export is {kib} KiB");
}

/// The light marker's core colour (marker.wgsl: 1.0, 0.95, 0.6), written to an 8-bit target.
const MARKER_CORE: [u8; 3] = [255, 242, 153];

#[test]
fn no_marker_removes_the_light_disc_and_nothing_else() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (w, h) = (400u32, 300u32);
    let size = [w.to_string(), h.to_string()];
    let render = |name: &str, extra: &[&str]| {
        let mut args = vec![
            "render",
            "--out",
            name,
            "--width",
            size[0].as_str(),
            "--height",
            size[1].as_str(),
        ];
        args.extend_from_slice(extra);
        let out = specular_lab(&args, dir.path());
        assert_eq!(out.status.code(), Some(0), "{extra:?}: {}", stderr(&out));
        image::open(dir.path().join(name))
            .expect("png")
            .into_rgba8()
    };
    let with = render("with.png", &[]);
    let without = render("without.png", &["--no-marker"]);
    // The chapter's light is at the origin and the eye at (0, 0, 3) looks straight at it along
    // −z: the light projects onto the image centre. The disc's radius is 1.2 % of the height
    // (3.6 px here).
    let (cx, cy) = (f64::from(w) / 2.0, f64::from(h) / 2.0);
    let radius = 0.012 * f64::from(h);
    let core = with.get_pixel(w / 2, h / 2).0;
    eprintln!(
        "centre with the marker {core:?}, without {:?}",
        without.get_pixel(w / 2, h / 2).0
    );
    // Rasterized and written as 8 bits: within 1 of the shader's colour.
    for k in 0..3 {
        assert!(
            core[k].abs_diff(MARKER_CORE[k]) <= 1,
            "centre {core:?}: the marker's core is {MARKER_CORE:?}"
        );
    }
    let mut inside_changed = 0;
    for (x, y, p) in without.enumerate_pixels() {
        let d = (f64::from(x) + 0.5 - cx).hypot(f64::from(y) + 0.5 - cy);
        let differs = p != with.get_pixel(x, y);
        // One pixel of margin for the disc's rasterized edge.
        if d > radius + 1.0 {
            assert!(
                !differs,
                "--no-marker changed ({x}, {y}), {d:.1} px from the light"
            );
        } else if d < 0.7 * radius {
            // The core, where the marker was drawn: no marker colour without it.
            inside_changed += usize::from(differs);
            let q = p.0;
            assert!(
                (0..3).any(|k| q[k].abs_diff(MARKER_CORE[k]) > 8),
                "({x}, {y}) still has the marker's colour {q:?}"
            );
        }
    }
    assert!(inside_changed > 0, "the marker's core was not removed");
}
