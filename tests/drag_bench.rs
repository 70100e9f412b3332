//! `bench` section 6 through the binary: real pointer drags on a display of the benchmark's own,
//! counted from outside the app in its framebuffer, against the empty eframe window.

use crate::common::{cli_command, stderr};

/// Section 6's tables, each a list of rows: a case id and the row's cells.
fn tables(text: &str) -> Vec<Vec<(String, Vec<String>)>> {
    let mut tables: Vec<Vec<(String, Vec<String>)>> = Vec::new();
    for line in text.lines().map(str::trim) {
        let Some(row) = line.strip_prefix("| ") else {
            continue;
        };
        if row.starts_with("case ") {
            tables.push(Vec::new());
            continue;
        }
        if row.starts_with("---") {
            continue;
        }
        let cells: Vec<String> = row
            .trim_end_matches(" |")
            .split(" | ")
            .map(str::to_owned)
            .collect();
        if let Some(table) = tables.last_mut() {
            table.push((cells[0].clone(), cells[1..].to_vec()));
        }
    }
    tables
}

/// A cell's number (a "–" is NaN; "91 (1.83)" is 91).
fn number(cell: &str) -> f64 {
    cell.split_whitespace()
        .next()
        .and_then(|n| n.parse().ok())
        .unwrap_or(f64::NAN)
}

/// Two short drags (the shininess rail in single view, a model file's parameter in the
/// difference view) between the two runs of the empty window: each case presents frames while
/// it is dragged, its app ran a UI frame for each presented one and rendered the viewport, and
/// each "ours / empty" is its median gap over the mean of the baselines' medians.
#[test]
fn section_6_drags_the_apps_controls_and_the_empty_window_and_divides_their_gaps() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = cli_command(
        &[
            "bench",
            "--drag-only",
            "--drag-seconds",
            "1.5",
            "--drag-cases",
            "single/shininess-rail,difference/model-parameter",
        ],
        dir.path(),
    )
    .output()
    .expect("the binary runs");
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    eprintln!("{text}");
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(!text.contains("skipped"), "{text}");
    let tables = tables(&text);
    assert_eq!(
        tables.len(),
        3,
        "the timed drags, the breakdown, the attribution: {text}"
    );
    let rows: Vec<(String, Vec<f64>)> = tables[0]
        .iter()
        .map(|(id, cells)| (id.clone(), cells.iter().map(|c| number(c)).collect()))
        .collect();
    let ids: Vec<&str> = rows.iter().map(|(id, _)| id.as_str()).collect();
    assert_eq!(
        ids,
        [
            "baseline/empty-window (first)",
            "single/shininess-rail",
            "difference/model-parameter",
            "baseline/empty-window (last)"
        ]
    );
    // Columns: frames/s, median gap, p90 gap, ours / empty, UI frames, renders.
    let baseline_gap = 0.5 * (rows[0].1[1] + rows[3].1[1]);
    for (id, n) in &rows {
        let (fps, median, p90, ratio, ui_frames, renders) = (n[0], n[1], n[2], n[3], n[4], n[5]);
        // At least two presented frames in the 1.5 s drag (a gap to measure), even on a loaded
        // machine with a debug build; the figures themselves are the benchmark's, not a test's.
        let presented = (fps * 1.5).round();
        assert!(presented >= 2.0, "{id}: {fps} frames/s");
        assert!(median > 0.0 && median <= p90, "{id}: {median} ≤ {p90}");
        // Printed to two decimals.
        assert!(
            (ratio - median / baseline_gap).abs() <= 0.01 + 0.01 * ratio,
            "{id}: {ratio} vs {median} / {baseline_gap}"
        );
        // Every presented change was drawn by a UI frame of the window (one of slack for the
        // frame that straddles the press).
        assert!(
            ui_frames + 1.0 >= presented,
            "{id}: {ui_frames} UI frames, {presented} presented"
        );
        if id.starts_with("baseline") {
            assert!(renders < 0.5, "{id}: {renders} renders");
        } else {
            // The drag changed the scene: the viewport rendered during it.
            assert!(renders >= 1.0, "{id}: {renders} renders");
        }
    }
    // The breakdown: the empty window and each case, with their tessellated meshes (a
    // triangle list: at least as many indices as vertices), and the app's viewport frames
    // uploaded as textures (the readback path on lavapipe).
    let breakdown = &tables[1];
    let ids: Vec<&str> = breakdown.iter().map(|(id, _)| id.as_str()).collect();
    assert_eq!(
        ids,
        [
            "baseline/empty-window-slider",
            "single/shininess-rail",
            "difference/model-parameter"
        ]
    );
    for (id, cells) in breakdown {
        let n: Vec<f64> = cells.iter().map(|c| number(c)).collect();
        let (interval, ui, rest, vertices, indices, uploads) = (n[0], n[1], n[2], n[3], n[4], n[6]);
        assert!(interval > 0.0 && ui >= 0.0 && rest > 0.0, "{id}: {cells:?}");
        // The rest is the interval less the UI's time (each a median: to a few ms).
        assert!(rest <= interval + 1.0, "{id}: {cells:?}");
        assert!(vertices > 0.0 && indices >= vertices, "{id}: {cells:?}");
        if !id.starts_with("baseline") {
            assert!(uploads > 0.0, "{id}: {cells:?}");
        }
    }
    // What each part costs: the shininess-rail drag, as shipped and with three parts left out.
    let attribution = &tables[2];
    assert_eq!(attribution.len(), 1, "{attribution:?}");
    let (id, cells) = &attribution[0];
    assert_eq!(id, "single/shininess-rail");
    assert_eq!(cells.len(), 4);
    assert!(cells.iter().all(|c| number(c) > 0.0), "{cells:?}");
}

#[test]
fn bad_drag_options_name_their_flag_and_exit_2() {
    let dir = tempfile::tempdir().expect("tempdir");
    for (args, flag) in [
        (
            &["bench", "--drag-cases", "single/nope"][..],
            "--drag-cases",
        ),
        (&["bench", "--drag-seconds", "0.1"][..], "--drag-seconds"),
        (
            &["bench", "--drag-only", "--drag-seconds", "0"][..],
            "--drag-only",
        ),
    ] {
        let out = cli_command(args, dir.path())
            .output()
            .expect("the binary runs");
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = stderr(&out);
        assert!(err.contains(flag), "{args:?}: {err}");
    }
}
