//! Tests of the metrics, the front, the text forms, the files and the chart.

#![allow(clippy::float_cmp)]

use std::path::Path;

use super::chart::PALETTE;
use super::table::CSV_HEADER;
use super::*;
use crate::cpu::reference::ReferenceImage;

/// A `w` × `h` reference whose colour is exactly `level` / 255 in every channel, with the
/// left half of the columns on the floor.
fn flat_reference(w: u32, h: u32, level: f64) -> ReferenceImage {
    let n = (w * h) as usize;
    ReferenceImage {
        width: w,
        height: h,
        color: vec![[level / 255.0; 3]; n],
        specular: vec![0.0; n],
        floor: (0..n).map(|i| (i as u32 % w) < w / 2).collect(),
    }
}

fn flat_image(w: u32, h: u32, value: u8) -> image::RgbaImage {
    image::RgbaImage::from_pixel(w, h, image::Rgba([value, value, value, 255]))
}

fn variant(name: &str, ms: f64, rmse: f64) -> VariantResult {
    VariantResult {
        name: name.to_owned(),
        timing: Timing {
            median_ms: ms,
            q1_ms: ms * 0.95,
            q3_ms: ms * 1.05,
            min_ms: ms * 0.9,
            max_ms: ms * 1.2,
            frames: 100,
            method: "GPU timestamps".to_owned(),
            wall_median_ms: ms * 1.5,
        },
        full: ErrorMetrics {
            rmse,
            max_abs: rmse * 3.0,
            psnr_db: psnr_db(rmse),
            share_over_1_lsb: 0.25,
        },
        specular: ErrorMetrics {
            rmse: rmse / 2.0,
            max_abs: rmse,
            psnr_db: psnr_db(rmse / 2.0),
            share_over_1_lsb: 0.125,
        },
        note: String::new(),
    }
}

fn sample_report() -> Report {
    let mut exact = variant("per-pixel f32", 1.0, 0.0);
    exact.note = "as shipped | default".to_owned();
    Report {
        title: "Error against run time".to_owned(),
        scene_description: "Chapter floor, Blinn-Phong, shininess 32.".to_owned(),
        adapter: "Test adapter".to_owned(),
        width: 64,
        height: 48,
        reference: "f64 CPU, 8×8 supersampled".to_owned(),
        variants: vec![
            exact,
            variant("Gouraud 4×4", 0.5, 12.0),
            variant("SSAA 4×4", 9.0, 0.0),
            variant("naive pow", 1.5, 0.5),
        ],
    }
}

#[test]
fn identical_images_have_no_error() {
    let reference = flat_reference(7, 5, 100.0);
    let m = full_image_error(&flat_image(7, 5, 100), &reference);
    assert_eq!(m.rmse, 0.0);
    assert_eq!(m.max_abs, 0.0);
    assert_eq!(m.psnr_db, f64::INFINITY);
    assert_eq!(m.share_over_1_lsb, 0.0);
    // Exactly 1 LSB off is not "more than 1 LSB".
    let m = full_image_error(&flat_image(7, 5, 101), &reference);
    assert!((m.rmse - 1.0).abs() < 1e-9);
    assert_eq!(m.share_over_1_lsb, 0.0);
}

#[test]
fn constant_offset_of_two_lsb() {
    let reference = flat_reference(9, 4, 60.0);
    let m = full_image_error(&flat_image(9, 4, 62), &reference);
    assert!((m.rmse - 2.0).abs() < 1e-9, "{m:?}");
    assert!((m.max_abs - 2.0).abs() < 1e-9, "{m:?}");
    assert_eq!(m.share_over_1_lsb, 1.0);
    assert!((m.psnr_db - 20.0 * 127.5f64.log10()).abs() < 1e-9);
}

#[test]
fn known_psnr_and_mixed_errors() {
    // 25.5 LSB everywhere: PSNR = 20 log10(255 / 25.5) = 20 dB.
    let reference = flat_reference(4, 4, 74.5);
    let m = full_image_error(&flat_image(4, 4, 100), &reference);
    assert!((m.rmse - 25.5).abs() < 1e-9);
    assert!((m.psnr_db - 20.0).abs() < 1e-9);
    assert_eq!(psnr_db(2.55), 40.0);
    assert_eq!(psnr_db(0.0), f64::INFINITY);

    // One channel of one pixel 3 LSB off, the rest exact; alpha plays no part.
    let reference = flat_reference(2, 2, 10.0);
    let mut img = flat_image(2, 2, 10);
    img.put_pixel(1, 1, image::Rgba([10, 13, 10, 0]));
    let m = full_image_error(&img, &reference);
    assert!((m.rmse - (9.0f64 / 12.0).sqrt()).abs() < 1e-9);
    assert!((m.max_abs - 3.0).abs() < 1e-9);
    assert_eq!(m.share_over_1_lsb, 1.0 / 12.0);

    // A continuous reference: a correctly rounded image is at most 0.5 off.
    let reference = flat_reference(3, 3, 100.4);
    let m = full_image_error(&flat_image(3, 3, 100), &reference);
    assert!((m.max_abs - 0.4).abs() < 1e-9);
}

#[test]
fn empty_image_reports_no_error() {
    let reference = flat_reference(0, 0, 0.0);
    let m = full_image_error(&flat_image(0, 0, 0), &reference);
    assert_eq!(m.rmse, 0.0);
    assert_eq!(m.psnr_db, f64::INFINITY);
    assert_eq!(specular_error(&[], &reference), m);
}

#[test]
#[should_panic(expected = "differ in size")]
fn size_mismatch_panics() {
    let _ = full_image_error(&flat_image(3, 3, 0), &flat_reference(3, 4, 0.0));
}

#[test]
fn specular_error_counts_floor_pixels_only() {
    let (w, h) = (8, 3);
    let mut reference = flat_reference(w, h, 0.0);
    for (i, s) in reference.specular.iter_mut().enumerate() {
        *s = (i % 5) as f64 / 50.0;
    }
    // On the floor (left half) 4 LSB too bright; off the floor wildly wrong, which must
    // not count.
    let specular: Vec<f64> = reference
        .specular
        .iter()
        .zip(&reference.floor)
        .map(|(&s, &f)| if f { s + 4.0 / 255.0 } else { s + 0.9 })
        .collect();
    let m = specular_error(&specular, &reference);
    assert!((m.rmse - 4.0).abs() < 1e-9, "{m:?}");
    assert!((m.max_abs - 4.0).abs() < 1e-9);
    assert_eq!(m.share_over_1_lsb, 1.0);

    // Half the floor pixels exact, half 2 LSB off.
    let mut specular = reference.specular.clone();
    let floor: Vec<usize> = (0..specular.len())
        .filter(|&i| reference.floor[i])
        .collect();
    for &i in floor.iter().step_by(2) {
        specular[i] += 2.0 / 255.0;
    }
    for (i, s) in specular.iter_mut().enumerate() {
        if !reference.floor[i] {
            *s = 1.0;
        }
    }
    let m = specular_error(&specular, &reference);
    assert_eq!(floor.len(), 12);
    assert!((m.rmse - 2.0f64.sqrt()).abs() < 1e-9, "{m:?}");
    assert_eq!(m.share_over_1_lsb, 0.5);
}

#[test]
fn pareto_front_of_a_hand_made_set() {
    // `variant` times spread from 0.9× to 1.2× the median.
    let variants = vec![
        variant("a", 1.0, 5.0),
        variant("b", 2.0, 3.0),
        // The same point as b: b stands for both.
        variant("b-twin", 2.0, 3.0),
        // Slower than b beyond the noise (2.0 < 0.9 × 3.0) at the same error: dominated.
        variant("slow-b", 3.0, 3.0),
        variant("fastest", 0.5, 10.0),
        variant("best", 4.0, 1.0),
        // As fast as best but worse beyond the reference's uncertainty: dominated.
        variant("worse-best", 4.0, 2.0),
        // Dominated by b on both counts.
        variant("bad", 5.0, 5.0),
        // Cannot be compared.
        variant("nan", f64::NAN, 0.0),
        // Within the noise of b in both (slower, 0.05 LSB better): a tie, b stands for it.
        variant("noisy-b", 2.1, 2.95),
    ];
    assert_eq!(pareto_front(&variants), vec![4, 0, 1, 5]);
    assert!(pareto_front(&[]).is_empty());
    assert_eq!(pareto_front(&variants[..1]), vec![0]);
}

#[test]
fn differences_within_the_noise_are_ties() {
    use super::{RMSE_TIE_LSB, error_tie, time_tie};
    assert!((RMSE_TIE_LSB - 0.19).abs() < 1e-12);
    // RMSE: within 0.19 LSB a tie, beyond it not.
    assert!(error_tie(
        &variant("x", 1.0, 1.85),
        &variant("y", 1.0, 1.85 + 0.18)
    ));
    assert!(!error_tie(
        &variant("x", 1.0, 1.85),
        &variant("y", 1.0, 1.85 + 0.20)
    ));
    // Time: overlapping quartiles (9.5–10.5 against 10.45–11.55) are a tie; an upper quartile
    // below the other's lower one (8.4 against 9.5) is not.
    assert!(time_tie(&variant("x", 10.0, 1.0), &variant("y", 11.0, 1.0)));
    assert!(!time_tie(&variant("x", 8.0, 1.0), &variant("y", 10.0, 1.0)));
}

#[test]
fn one_stalled_frame_does_not_tie_variants_whose_quartiles_are_apart() {
    use super::time_tie;
    // As seen on this machine: one frame of 1405 ms among frames of 5-11 ms. Its min–max spans
    // the other's median (the old rule's tie), its quartiles do not.
    let mut stalled = variant("stalled", 10.0, 1.0);
    stalled.timing.min_ms = 5.0;
    stalled.timing.max_ms = 1405.0;
    stalled.timing.q1_ms = 9.8;
    stalled.timing.q3_ms = 10.2;
    let mut slower = variant("slower", 20.0, 1.0);
    slower.timing.q1_ms = 19.5;
    slower.timing.q3_ms = 20.5;
    assert!(slower.timing.median_ms < stalled.timing.max_ms);
    assert!(!time_tie(&stalled, &slower));
    assert_eq!(pareto_front(&[slower, stalled]), vec![1]);
    // Quartiles that overlap by a hair still tie.
    let mut close = variant("close", 10.3, 1.0);
    close.timing.q1_ms = 10.19;
    close.timing.q3_ms = 10.5;
    let mut stalled = variant("stalled", 10.0, 1.0);
    stalled.timing.q1_ms = 9.8;
    stalled.timing.q3_ms = 10.2;
    assert!(time_tie(&stalled, &close));
}

#[test]
fn every_variant_is_timed_once_a_round_in_a_rotated_order() {
    use super::run::{round_frames, timing_schedule};
    let schedule = timing_schedule(4, 5);
    assert_eq!(schedule.len(), 5);
    for order in &schedule {
        let mut sorted = order.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, vec![0, 1, 2, 3], "{schedule:?}");
    }
    // Each variant opens a round in turn: none always follows the same one.
    let firsts: Vec<usize> = schedule.iter().map(|o| o[0]).collect();
    assert_eq!(firsts, vec![0, 1, 2, 3, 0]);
    // 30 frames over 5 rounds: 6 each; 32: two rounds of 7 first.
    assert_eq!(
        (0..5).map(|r| round_frames(30, 5, r)).collect::<Vec<_>>(),
        vec![6; 5]
    );
    assert_eq!(
        (0..5).map(|r| round_frames(32, 5, r)).collect::<Vec<_>>(),
        vec![7, 7, 6, 6, 6]
    );
    assert_eq!((0..5).map(|r| round_frames(3, 5, r)).sum::<usize>(), 3);
}

#[test]
fn naive_pow_at_the_shipped_rmse_and_a_slower_time_is_not_pareto_optimal() {
    // As the app's Report showed it: the same RMSE to a few thousandths (the strict rule
    // kept naive pow for being 0.002 LSB better), slower.
    let shipped = variant("per-pixel (shipped)", 7.7, 1.849);
    for naive_ms in [8.0, 12.0] {
        let naive = variant("naive pow", naive_ms, 1.847);
        let front = pareto_front(&[
            shipped.clone(),
            naive,
            variant("supersampled 2×2", 30.0, 1.03),
        ]);
        assert_eq!(front, vec![0, 2], "naive pow at {naive_ms} ms");
    }
    // A real gain in error beyond the noise keeps a variant slower beyond the noise on the
    // front; at a time within the noise it takes the shipped one's place.
    let better = variant("better", 12.0, 1.5);
    assert_eq!(pareto_front(&[shipped.clone(), better]), vec![0, 1]);
    let as_fast = variant("as fast, better", 8.0, 1.5);
    assert_eq!(pareto_front(&[shipped, as_fast]), vec![1]);
}

#[test]
fn markdown_lists_every_variant_and_the_front() {
    let report = sample_report();
    let md = report.to_markdown();
    for v in &report.variants {
        assert!(md.contains(&v.name), "{} missing", v.name);
    }
    assert!(md.starts_with("# Error against run time\n"));
    assert!(md.contains("Test adapter"));
    assert!(md.contains("64 × 48 px"));
    assert!(md.contains("f64 CPU, 8×8 supersampled"));
    assert!(md.contains("- Timing: GPU timestamps\n"));
    assert!(md.contains("Pareto front (time vs full-image RMSE): Gouraud 4×4 → per-pixel f32\n"));
    // The pipe in the note must not split the table cell.
    assert!(md.contains("as shipped \\| default"));
    assert!(md.contains("| inf |"));
    assert!(md.contains("- #e69f00: per-pixel f32\n"));
    assert!(md.contains("- #56b4e9: Gouraud 4×4\n"));
    // The GPU figure names its method and the wall clock stands beside it.
    assert!(md.contains("  - GPU timestamps: GPU time from timestamp queries"));
    assert!(md.contains("| wall clock ms |"));
    // Every table row has the 14 columns of the header.
    let rows: Vec<&str> = md.lines().filter(|l| l.starts_with("| ")).collect();
    assert_eq!(rows.len(), 1 + report.variants.len());
    for row in rows {
        assert_eq!(row.replace("\\|", "").matches('|').count(), 16, "{row}");
    }
}

#[test]
fn csv_round_trip() {
    let mut report = sample_report();
    report.variants[1].name = "Gouraud, \"coarse\" 4×4".to_owned();
    report.variants[1].note = "two\nlines, with comma".to_owned();
    report.variants[2].timing.median_ms = 1.0 / 3.0;
    report.variants[2].timing.min_ms = 0.3;
    report.variants[2].timing.max_ms = 0.4;
    report.variants[2].timing.q1_ms = 0.32;
    report.variants[2].timing.q3_ms = 0.35;
    report.variants[2].full.max_abs = 1e-300;
    let csv = report.to_csv();
    assert!(csv.starts_with("variant,median_ms,"));
    assert!(csv.contains(",inf,"));
    let back = Report::from_csv(&csv).expect("parses");
    assert_eq!(back, report.variants);
    // Windows line ends read back the same.
    let crlf = csv.replace('\n', "\r\n");
    let back = Report::from_csv(&crlf).expect("parses");
    assert_eq!(back[0], report.variants[0]);
    assert_eq!(back[1].name, report.variants[1].name);
    // The pareto column marks the front: the 1/3 ms exact variant dominates all others.
    assert_eq!(pareto_front(&report.variants), vec![2]);
    assert_eq!(csv.matches(",true,").count(), 1);
    assert_eq!(csv.matches(",false,").count(), 3);
    // NaN survives too, though it never compares equal.
    report.variants[0].full.rmse = f64::NAN;
    let back = Report::from_csv(&report.to_csv()).expect("parses");
    assert!(back[0].full.rmse.is_nan());
    assert!(
        Report::from_csv(&Report::default().to_csv())
            .expect("header only")
            .is_empty()
    );
}

#[test]
fn csv_errors_name_the_line_and_problem() {
    let csv = sample_report().to_csv();
    let err = |text: &str| match Report::from_csv(text) {
        Err(ReportError::Csv { line, reason }) => (line, reason),
        other => panic!("expected a CSV error, got {other:?}"),
    };
    assert_eq!(err("").0, 1);
    assert_eq!(err("name,ms\n").0, 1);
    let bad = csv.replacen(",1,0.9,", ",one,0.9,", 1);
    let (line, reason) = err(&bad);
    assert_eq!(line, 2);
    assert!(reason.contains("median_ms"), "{reason}");
    let short = format!("{}x,1\n", CSV_HEADER.join(",") + "\n");
    assert!(err(&short).1.contains("2 fields"));
    // An unclosed quote swallows the rest of the text (the csv crate's reading): the record it
    // starts is then short, and named by its line.
    let (line, reason) = err(&format!("{csv}\"open"));
    assert_eq!(line, csv.lines().count() + 1);
    assert!(reason.contains("1 fields"), "{reason}");
    assert!(
        err(&csv.replacen(",true,", ",yes,", 1))
            .1
            .contains("pareto")
    );
    let message = ReportError::Csv {
        line: 3,
        reason: "x".to_owned(),
    }
    .to_string();
    assert_eq!(message, "report CSV, line 3: x");
}

fn dir_names(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("readable")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[test]
fn report_files_are_written_refused_and_overwritten() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let dir = tmp.path().join("nested").join("report");
    let report = sample_report();
    let chart = ChartFiles {
        png: b"not really a png".to_vec(),
        svg: "<svg/>".to_owned(),
    };
    let paths = write_report_files(&dir, &report, Some(&chart), false).expect("written");
    assert_eq!(
        paths,
        vec![
            dir.join("report.md"),
            dir.join("report.csv"),
            dir.join("report.png"),
            dir.join("report.svg")
        ]
    );
    let all = ["report.csv", "report.md", "report.png", "report.svg"];
    assert_eq!(dir_names(&dir), all);
    let csv = std::fs::read_to_string(dir.join("report.csv")).expect("csv");
    assert_eq!(Report::from_csv(&csv).expect("parses"), report.variants);
    assert_eq!(
        std::fs::read(dir.join("report.png")).expect("png"),
        chart.png
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("report.svg")).expect("svg"),
        chart.svg
    );

    // Only the CSV exists: nothing may be written, the CSV stays as it was.
    let other = tmp.path().join("other");
    std::fs::create_dir(&other).expect("dir");
    std::fs::write(other.join("report.csv"), "old").expect("old csv");
    match write_report_files(&other, &report, Some(&chart), false) {
        Err(ReportError::Export(ExportError::Exists(p))) => {
            assert_eq!(p, other.join("report.csv"));
        }
        result => panic!("expected Exists, got {result:?}"),
    }
    assert_eq!(dir_names(&other), ["report.csv"]);
    assert_eq!(
        std::fs::read_to_string(other.join("report.csv")).expect("csv"),
        "old"
    );

    // With overwrite everything is (re)written; without a chart no PNG or SVG appears.
    let paths = write_report_files(&other, &report, None, true).expect("overwritten");
    assert_eq!(paths.len(), 2);
    assert_eq!(dir_names(&other), ["report.csv", "report.md"]);
    assert_eq!(
        std::fs::read_to_string(other.join("report.csv")).expect("csv"),
        report.to_csv()
    );
    assert_eq!(
        std::fs::read_to_string(other.join("report.md")).expect("md"),
        report.to_markdown()
    );
    // Refused again without overwrite once the files exist, and no temporary file left.
    assert!(write_report_files(&dir, &report, Some(&chart), false).is_err());
    assert_eq!(dir_names(&dir), all);
}

#[test]
fn report_folder_that_is_a_file_is_an_error() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let file = tmp.path().join("plain");
    std::fs::write(&file, "x").expect("file");
    let err = write_report_files(&file, &sample_report(), None, true).expect_err("a file");
    assert!(matches!(err, ReportError::Folder { .. }));
    assert!(err.to_string().contains("plain"), "{err}");
}

/// The eleven variants a real report has, with spread-out times and errors.
fn eleven_variants() -> Report {
    let names = [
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
    Report {
        title: "specular-lab: error against run time".to_owned(),
        adapter: "Test adapter (Vulkan, Cpu)".to_owned(),
        width: 800,
        height: 600,
        variants: names
            .iter()
            .enumerate()
            .map(|(i, name)| {
                let k = i as f64;
                variant(name, 2.0 + 9.0 * k, 40.0 / (1.0 + k * k))
            })
            .collect(),
        ..Report::default()
    }
}

#[test]
fn every_variant_has_a_look_of_its_own() {
    // Colour and marker together: no two of a report's variants look alike.
    let looks: Vec<([u8; 3], Marker)> = (0..11)
        .map(|i| (super::chart::palette_colour(i), Marker::of(i)))
        .collect();
    for (i, a) in looks.iter().enumerate() {
        for b in &looks[i + 1..] {
            assert_ne!(a, b);
        }
    }
    // The colours alone are distinct too, from the colour-blind-safe palette first.
    let mut colours: Vec<[u8; 3]> = looks.iter().map(|l| l.0).collect();
    assert_eq!(colours[0], PALETTE[0]);
    colours.sort_unstable();
    colours.dedup();
    assert_eq!(colours.len(), 11);
}

#[test]
fn the_svg_chart_names_its_title_axes_and_every_variant_in_text() {
    let report = eleven_variants();
    let svg = error_time_chart_svg(&report, 900, 600).expect("svg");
    assert!(svg.starts_with("<svg"), "{}", &svg[..svg.len().min(80)]);
    // The text elements, as a reader (or a screen reader) finds them.
    let texts: Vec<String> = svg
        .split("<text")
        .skip(1)
        .filter_map(|t| {
            let start = t.find('>')? + 1;
            let end = t.find("</text>")?;
            Some(
                t[start..end]
                    .replace("&amp;", "&")
                    .replace("&lt;", "<")
                    .replace("&gt;", ">"),
            )
        })
        .collect();
    let has = |wanted: &str| texts.iter().any(|t| t.trim() == wanted);
    assert!(
        has("Error against run time: 800 × 600 px on Test adapter (Vulkan, Cpu)"),
        "{texts:?}"
    );
    assert!(has("GPU time per frame (ms)"), "{texts:?}");
    assert!(
        has("RMSE against the f64 reference (8-bit units)"),
        "{texts:?}"
    );
    for v in &report.variants {
        assert!(has(&v.name), "{} is not in the legend: {texts:?}", v.name);
    }
    assert!(has("Pareto front"), "{texts:?}");
    // Tick labels on both log axes: the decades 1, 10 and 100 ms of the time axis at least.
    for label in ["1", "10", "100"] {
        assert!(has(label), "no tick label {label}: {texts:?}");
    }
}

#[test]
fn the_png_chart_draws_every_variant_in_its_colour() {
    let report = eleven_variants();
    let (img, palette) = error_time_chart(&report, 900, 600).expect("png");
    assert_eq!(img.dimensions(), (900, 600));
    assert_eq!(palette.len(), report.variants.len());
    // Every variant's colour appears: its marker in the plot and its legend row.
    for (v, &[r, g, b]) in report.variants.iter().zip(&palette) {
        let pixels = img.pixels().filter(|p| p.0 == [r, g, b, 255]).count();
        assert!(pixels >= 40, "{}: {pixels} pixels of its colour", v.name);
    }
    // The right 30 % holds the legend: the data never runs under it. The leftmost variant's
    // colour is found in the plot part as well as in the legend.
    let [r, g, b] = palette[0];
    let in_plot = img
        .enumerate_pixels()
        .filter(|(x, _, p)| *x < 630 && p.0 == [r, g, b, 255])
        .count();
    assert!(in_plot >= 20, "{in_plot}");
}

#[test]
fn a_chart_too_small_to_read_is_refused_by_name() {
    let report = eleven_variants();
    for (w, h) in [(0, 0), (30, 7), (479, 600), (900, 319)] {
        let err = error_time_chart(&report, w, h).expect_err("too small");
        assert!(matches!(err, ReportError::Chart(_)), "{err}");
        assert!(err.to_string().contains(&format!("{w}×{h}")), "{err}");
        assert!(error_time_chart_svg(&report, w, h).is_err());
    }
}

/// The chart as a snapshot: a change to its look shows as a diff against
/// `tests/snapshots/report_chart.png`. Text is rasterized by `ab_glyph` from a font in the binary,
/// so the image is the same on every machine; `UPDATE_SNAPSHOTS=1` rewrites it.
#[test]
fn the_chart_matches_its_snapshot() {
    let report = eleven_variants();
    let (img, _) = error_time_chart(&report, 900, 600).expect("png");
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/snapshots/report_chart.png");
    if std::env::var_os("UPDATE_SNAPSHOTS").is_some() {
        img.save(&path).expect("snapshot written");
    }
    let expected = image::open(&path).expect("snapshot").into_rgba8();
    assert_eq!(expected.dimensions(), img.dimensions());
    let differing = expected
        .pixels()
        .zip(img.pixels())
        .filter(|(a, b)| a != b)
        .count();
    // Pixel-exact on one machine; a thousandth of the pixels leaves room for a different
    // rounding of anti-aliased edges elsewhere, far less than one changed label or marker.
    assert!(
        differing <= (img.width() * img.height()) as usize / 1000,
        "{differing} pixels differ from {}",
        path.display()
    );
}

#[test]
fn the_verdict_names_the_front_and_where_the_shipped_variant_stands() {
    use super::verdict;
    // On the front: fastest and most accurate.
    let on = [
        variant("per-pixel (shipped)", 5.0, 1.0),
        variant("Gouraud 4×4", 8.0, 9.0),
    ];
    let words = verdict(&on);
    assert!(
        words.starts_with("Verdict: the Pareto front is per-pixel (shipped).")
            && words.contains("The shipped per-pixel (shipped) is on it."),
        "{words}"
    );
    assert!(!words.contains("Naive pow"), "{words}");
    // Tied in both with naive pow, which comes first in time order and stands for both; the
    // verdict says why naive pow is not shipped all the same.
    let tied = [
        variant("per-pixel (shipped)", 5.1, 1.9),
        variant("naive pow", 5.0, 1.9),
    ];
    let words = verdict(&tied);
    assert!(
        words.contains("Pareto front is naive pow.")
            && words.contains("ties with naive pow within the noise")
            && words.contains("Naive pow is not shipped"),
        "{words}"
    );
    // Beaten beyond the noise in both: by how much, in numbers.
    let beaten = [
        variant("per-pixel (shipped)", 10.0, 3.0),
        variant("supersampled 2×2", 5.0, 1.0),
    ];
    let words = verdict(&beaten);
    assert!(
        words.contains(
            "is beaten by supersampled 2×2 (5.00 against 10.00 ms, RMSE 1.000 against 3.000)"
        ),
        "{words}"
    );
}
