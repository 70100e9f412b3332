//! `bench` section 6 through the binary: real pointer drags on a display of the benchmark's own,
//! counted from outside the app in its framebuffer, against the empty eframe window.

use crate::common::{cli_command, stderr};

/// A row of section 6's table: its case id and its numbers (a "–" is NaN).
fn rows(text: &str) -> Vec<(String, Vec<f64>)> {
    text.lines()
        .filter_map(|l| l.trim().strip_prefix("| "))
        .filter(|l| !l.starts_with("case ") && !l.starts_with("---"))
        .map(|l| {
            let cells: Vec<&str> = l.trim_end_matches(" |").split(" | ").collect();
            let numbers = cells[1..cells.len() - 1]
                .iter()
                .map(|c| c.parse().unwrap_or(f64::NAN))
                .collect();
            (cells[0].to_owned(), numbers)
        })
        .collect()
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
    let rows = rows(&text);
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
    // Columns: frames/s, median gap, p90 gap, ours / empty, UI frames, UI CPU, renders,
    // viewport GPU.
    let baseline_gap = 0.5 * (rows[0].1[1] + rows[3].1[1]);
    for (id, n) in &rows {
        let (fps, median, p90, ratio, ui_frames, renders) = (n[0], n[1], n[2], n[3], n[4], n[6]);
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
