//! `specular-lab plot slice|albedo` as a user runs it: the files it writes (a PNG of the asked
//! size, a CSV whose header and rows are right, values checked against closed forms worked
//! here), and bad input refused by name with exit 2 and nothing left behind.

use crate::common::{files_in, specular_lab, stderr};
use std::path::Path;

/// The CSV's rows after its header, each as numbers (`true`/`false` as 1/0).
fn csv_rows(path: &Path) -> (String, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).expect("the CSV");
    let mut lines = text.lines();
    let header = lines.next().expect("a header").to_owned();
    let rows = lines
        .map(|line| {
            line.split(',')
                .map(|field| match field {
                    "true" => 1.0,
                    "false" => 0.0,
                    number => number.parse().expect("a number"),
                })
                .collect()
        })
        .collect();
    (header, rows)
}

#[test]
fn plot_slice_writes_a_png_of_the_asked_size_and_a_csv_of_every_sample() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = specular_lab(
        &[
            "plot",
            "slice",
            "--model",
            "phong",
            "--width",
            "700",
            "--height",
            "560",
            "--out",
            "slice.png",
        ],
        dir.path(),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let image = image::open(dir.path().join("slice.png"))
        .expect("a PNG")
        .into_rgba8();
    assert_eq!(image.dimensions(), (700, 560));
    let distinct: std::collections::HashSet<[u8; 4]> = image.pixels().map(|p| p.0).collect();
    assert!(distinct.len() > 100, "{} colours", distinct.len());

    let out = specular_lab(
        &[
            "plot",
            "slice",
            "--model",
            "blinn-phong",
            "--shininess",
            "32",
            "--samples",
            "300",
            "--out",
            "slice.csv",
        ],
        dir.path(),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let (header, rows) = csv_rows(&dir.path().join("slice.csv"));
    assert_eq!(header, "theta_h_deg,theta_d_deg,phi_d_deg,value");
    assert_eq!(rows.len(), 300 * 300);
    for row in &rows {
        // Blinn-Phong's slice is cos^n θh, whatever θd; every row at the default φd = 90°.
        assert_eq!(row.len(), 4);
        assert!((row[2] - 90.0).abs() < 1e-12, "{row:?}");
        let expected = row[0].to_radians().cos().powi(32);
        assert!((row[3] - expected).abs() < 1e-9, "{row:?}");
    }
    assert_eq!(files_in(dir.path()), ["slice.csv", "slice.png"]);
}

#[test]
fn plot_slice_of_a_model_file_runs_on_the_gpu_within_1_1024_of_the_closed_form() {
    let dir = tempfile::tempdir().expect("tempdir");
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/models/blinn-phong.wgsl");
    let out = specular_lab(
        &[
            "plot",
            "slice",
            "--model-file",
            file.to_str().expect("UTF-8 path"),
            "--param",
            "shininess=8",
            "--phi-d",
            "45",
            "--out",
            "file.csv",
        ],
        dir.path(),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let (_, rows) = csv_rows(&dir.path().join("file.csv"));
    assert_eq!(rows.len(), 256 * 256);
    for row in &rows {
        let expected = row[0].to_radians().cos().powi(8);
        // At φd = 45° part of the square lies below the horizon: 0 there.
        let (th, td, pd) = (
            row[0].to_radians(),
            row[1].to_radians(),
            row[2].to_radians(),
        );
        let light_z = td.cos() * th.cos() - td.sin() * pd.cos() * th.sin();
        let view_z = td.cos() * th.cos() + td.sin() * pd.cos() * th.sin();
        if light_z.min(view_z) > 1e-6 {
            assert!((row[3] - expected).abs() < 1.0 / 1024.0, "{row:?}");
        } else if light_z.min(view_z) < -1e-6 {
            assert!(row[3].abs() < f64::EPSILON, "{row:?}");
        }
    }
}

#[test]
fn plot_albedo_writes_the_curve_from_0_to_89_degrees() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = specular_lab(
        &[
            "plot",
            "albedo",
            "--model",
            "blinn-phong",
            "--normalized",
            "--out",
            "albedo.csv",
        ],
        dir.path(),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let (header, rows) = csv_rows(&dir.path().join("albedo.csv"));
    assert_eq!(header, "incidence_deg,albedo,error_bound,resolved");
    assert_eq!(rows.len(), 90);
    for (i, row) in rows.iter().enumerate() {
        assert!((row[0] - i as f64).abs() < 1e-12, "{row:?}");
        assert!(row[1] > 0.0 && row[1] <= 1.0 + row[2], "{row:?}");
    }
    // Energy-normalized: all of it comes back at normal incidence.
    assert!((rows[0][1] - 1.0).abs() <= rows[0][2], "{:?}", rows[0]);

    let out = specular_lab(
        &["plot", "albedo", "--model", "phong", "--out", "albedo.png"],
        dir.path(),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        String::from_utf8_lossy(&out.stdout).contains("factor taken as a BRDF"),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    let image = image::open(dir.path().join("albedo.png"))
        .expect("a PNG")
        .into_rgba8();
    assert_eq!(image.dimensions(), (800, 520));
}

/// `plot slice` of `lobe` (its flags) to `out` in `dir`, which must succeed.
fn slice_to(dir: &Path, lobe: &[&str], out: &str) -> (String, Vec<Vec<f64>>) {
    let mut args = vec!["plot", "slice"];
    args.extend(lobe);
    args.extend(["--out", out]);
    let run = specular_lab(&args, dir);
    assert!(run.status.success(), "{lobe:?}: {}", stderr(&run));
    csv_rows(&dir.join(out))
}

#[test]
fn plot_slice_minus_a_lobe_is_the_two_slices_subtracted() {
    let dir = tempfile::tempdir().expect("tempdir");
    // A model minus itself: 0 at every sample.
    let (header, rows) = slice_to(
        dir.path(),
        &["--model", "phong", "--minus-model", "phong"],
        "self.csv",
    );
    assert_eq!(
        header,
        "theta_h_deg,theta_d_deg,phi_d_deg,Phong 8 (f64 mirror),Phong 8 (f64 mirror),\
         difference: left − right"
    );
    assert_eq!(rows.len(), 256 * 256);
    assert!(rows.iter().any(|r| r[3] > 0.5), "the lobe is there");
    assert!(rows.iter().all(|r| r[5] == 0.0), "Phong − Phong is 0");

    // Phong − Blinn-Phong: each column is that model's own slice, and the last their
    // difference.
    let (_, pair) = slice_to(
        dir.path(),
        &[
            "--model",
            "phong",
            "--minus-model",
            "blinn-phong",
            "--minus-shininess",
            "16",
        ],
        "pair.csv",
    );
    let (_, phong) = slice_to(dir.path(), &["--model", "phong"], "phong.csv");
    let (_, blinn) = slice_to(
        dir.path(),
        &["--model", "blinn-phong", "--shininess", "16"],
        "blinn.csv",
    );
    assert_eq!(pair.len(), phong.len());
    let mut largest: f64 = 0.0;
    for ((row, p), b) in pair.iter().zip(&phong).zip(&blinn) {
        assert_eq!(&row[..3], &p[..3]);
        // The same values as the single slices, to the digit.
        assert_eq!(row[3].to_bits(), p[3].to_bits());
        assert_eq!(row[4].to_bits(), b[3].to_bits());
        // Blinn-Phong's slice is cos^16 θh.
        assert!(
            (row[4] - row[0].to_radians().cos().powi(16)).abs() < 1e-9,
            "{row:?}"
        );
        assert!((row[5] - (p[3] - b[3])).abs() <= 1e-15, "{row:?}");
        largest = largest.max(row[5].abs());
    }
    assert!(largest > 0.1, "Phong and Blinn-Phong differ: {largest}");

    // The PNG: both slices and the difference side by side.
    let out = specular_lab(
        &[
            "plot",
            "slice",
            "--model",
            "phong",
            "--minus-model",
            "blinn-phong",
            "--out",
            "pair.png",
        ],
        dir.path(),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let image = image::open(dir.path().join("pair.png")).expect("a PNG");
    assert_eq!((image.width(), image.height()), (3 * 760, 640));
}

#[test]
fn plot_refuses_bad_input_by_name_and_writes_nothing() {
    let dir = tempfile::tempdir().expect("tempdir");
    std::fs::write(dir.path().join("taken.png"), b"mine").expect("a file");
    let cases: [(&[&str], &str); 12] = [
        (&["slice", "--model", "phong", "--phi-d", "400"], "--phi-d"),
        (&["slice", "--model", "phong", "--phi-d", "NaN"], "--phi-d"),
        (&["slice", "--model", "phong", "--phi-d", "-1"], "--phi-d"),
        (&["slice", "--model", "ward"], "--model"),
        (
            &["slice", "--model", "phong", "--samples", "16"],
            "--samples",
        ),
        (
            &["slice", "--model", "phong", "--shininess", "-3"],
            "--shininess",
        ),
        (&["albedo", "--model-file", "missing.wgsl"], "--model-file"),
        (&["slice"], "--model"),
        (
            &["slice", "--model", "phong", "--minus-model", "ward"],
            "--minus-model",
        ),
        (
            &["slice", "--model", "phong", "--minus-shininess", "16"],
            "--minus-model",
        ),
        (
            &["slice", "--model", "phong", "--minus-param", "n=3"],
            "--minus-param",
        ),
        (
            &[
                "slice",
                "--model",
                "phong",
                "--minus-model-file",
                "missing.wgsl",
            ],
            "--minus-model-file",
        ),
    ];
    for (args, field) in cases {
        let mut all = vec!["plot"];
        all.extend(args);
        all.extend(["--out", "x.png"]);
        let out = specular_lab(&all, dir.path());
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(stderr(&out).contains(field), "{args:?}: {}", stderr(&out));
        assert_eq!(
            stderr(&out).lines().count(),
            1,
            "{args:?}: {}",
            stderr(&out)
        );
    }
    for out_path in ["no-such-folder/x.png", "taken.png", "x.txt"] {
        let out = specular_lab(
            &["plot", "slice", "--model", "phong", "--out", out_path],
            dir.path(),
        );
        assert_eq!(out.status.code(), Some(2), "{out_path}: {}", stderr(&out));
        assert!(
            stderr(&out).contains("--out"),
            "{out_path}: {}",
            stderr(&out)
        );
    }
    // Nothing written, and the existing file untouched.
    assert_eq!(files_in(dir.path()), ["taken.png"]);
    assert_eq!(
        std::fs::read(dir.path().join("taken.png")).expect("read"),
        b"mine"
    );
}
