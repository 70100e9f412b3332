//! Log axes for `egui_plot`, which has none: log10 is plotted, and the grid has a mark at every
//! 1, 2, …, 9 × 10^k, labelled at 1, 2 and 5 × 10^k where there is room. A plot spanning a
//! decade or two (the Report's times) shows several labelled values, not one decade.

use egui_plot::{GridInput, GridMark};

use crate::experiments::plot_style::decade_label;

/// The mantissas that get a label, where `egui_plot` finds room for it.
const LABELLED: [u32; 3] = [1, 2, 5];

/// Grid marks of a log10 axis over `input.bounds`: 10^k (the thickest lines), 2 and 5 × 10^k,
/// then the other mantissas (the thinnest).
#[must_use]
pub fn log_grid_marks(input: &GridInput) -> Vec<GridMark> {
    let (lo, hi) = input.bounds;
    if !(lo.is_finite() && hi.is_finite()) || hi - lo > 60.0 {
        return Vec::new();
    }
    let mut marks = Vec::new();
    for k in (lo.floor() as i32)..=(hi.ceil() as i32) {
        for m in 1..=9u32 {
            let value = f64::from(k) + f64::from(m).log10();
            if value < lo || value > hi {
                continue;
            }
            // `egui_plot` sizes a mark's line and decides on its label by its step size.
            let step_size = match m {
                1 => 1.0,
                m if LABELLED.contains(&m) => 0.3,
                _ => 0.1,
            };
            marks.push(GridMark { value, step_size });
        }
    }
    marks
}

/// The label of a mark of [`log_grid_marks`]: its value (10^mark) at 1, 2 and 5 × 10^k, as
/// report.png writes decades; nothing at the other mantissas.
#[must_use]
pub fn log_tick_label(mark: GridMark) -> String {
    let k = mark.value.floor();
    let mantissa = 10f64.powf(mark.value - k).round();
    // A mantissa of 1 to 9 (rounded): the cast is exact.
    let m = mantissa as u32;
    if LABELLED.contains(&m) {
        decade_label(mantissa * 10f64.powf(k))
    } else {
        String::new()
    }
}
