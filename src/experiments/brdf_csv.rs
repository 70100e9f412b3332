//! The BRDF views' values as CSV, one layout for the CLI's `plot slice|albedo --out FILE.csv`
//! and the app's exports: the slice a row per sample (θh, θd, φd, then a column per slice), the
//! albedo a row per incidence (then albedo, error bound and resolved per curve), the 3D lobe a
//! row per direction (θ, φ, then a column per lobe).

use super::albedo_curve::AlbedoCurve;
use super::csv_text;
use crate::analysis::lobe_surface::LobeSurface;
use crate::analysis::slice::Slice;

/// The slices (named by their columns' titles; one grid, the first's) as CSV: a header, then
/// one row per sample, θd row by row, θh along each. One slice is titled `value`.
#[must_use]
pub fn slice_csv(columns: &[(&str, &Slice)]) -> String {
    let Some((_, grid)) = columns.first() else {
        return String::new();
    };
    let header: Vec<String> = ["theta_h_deg", "theta_d_deg", "phi_d_deg"]
        .into_iter()
        .chain(columns.iter().map(|(title, _)| *title))
        .map(str::to_owned)
        .collect();
    let rows = grid.theta_d_deg.iter().enumerate().flat_map(|(d, td)| {
        grid.theta_h_deg.iter().enumerate().map(move |(h, th)| {
            [th.to_string(), td.to_string(), grid.phi_d_deg.to_string()]
                .into_iter()
                .chain(columns.iter().map(|(_, s)| s.value(h, d).to_string()))
                .collect::<Vec<String>>()
        })
    });
    csv_text(std::iter::once(header).chain(rows))
}

/// The curves (on one set of incidences, the first's) as CSV: a header, then one row per
/// incidence. One curve's columns are `albedo`, `error_bound`, `resolved`; several curves'
/// carry each curve's label after them, `albedo (Phong 8, factor taken as a BRDF)`.
#[must_use]
pub fn albedo_csv(curves: &[&AlbedoCurve]) -> String {
    let Some(first) = curves.first() else {
        return String::new();
    };
    let suffix = |curve: &AlbedoCurve| {
        if curves.len() == 1 {
            String::new()
        } else {
            format!(" ({})", curve.label)
        }
    };
    let header: Vec<String> = std::iter::once("incidence_deg".to_owned())
        .chain(curves.iter().flat_map(|c| {
            let s = suffix(c);
            ["albedo", "error_bound", "resolved"].map(|t| format!("{t}{s}"))
        }))
        .collect();
    let rows = first.incidence_deg.iter().enumerate().map(|(i, a)| {
        std::iter::once(a.to_string())
            .chain(curves.iter().flat_map(|c| {
                c.estimates.get(i).map_or_else(
                    || vec![String::new(); 3],
                    |e| {
                        vec![
                            e.value.to_string(),
                            e.error.to_string(),
                            e.resolved().to_string(),
                        ]
                    },
                )
            }))
            .collect::<Vec<String>>()
    });
    csv_text(std::iter::once(header).chain(rows))
}

/// The 3D lobes' values (named by their columns' titles; one grid, the first's) as CSV: a
/// header, then one row per direction ω, θ row by row, φ along each. One lobe is titled
/// `value`.
#[must_use]
pub fn lobe_csv(columns: &[(&str, &LobeSurface)]) -> String {
    let Some((_, grid)) = columns.first() else {
        return String::new();
    };
    let header: Vec<String> = ["theta_deg", "phi_deg"]
        .into_iter()
        .chain(columns.iter().map(|(title, _)| *title))
        .map(str::to_owned)
        .collect();
    let rows = grid.theta_deg.iter().enumerate().flat_map(|(r, t)| {
        grid.phi_deg.iter().enumerate().map(move |(c, p)| {
            [t.to_string(), p.to_string()]
                .into_iter()
                .chain(columns.iter().map(|(_, s)| s.value(r, c).to_string()))
                .collect::<Vec<String>>()
        })
    });
    csv_text(std::iter::once(header).chain(rows))
}
