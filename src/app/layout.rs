//! How the window's room is shared: the controls panel's width (the user drags its edge; the
//! width is remembered across runs), the plots panel's, and when the window is too narrow for
//! the plots beside the viewport.

use serde::{Deserialize, Serialize};

/// The controls panel's width at first start, in points.
pub const CONTROLS_WIDTH: f32 = 270.0;
/// The narrowest the controls panel can be dragged, in points: the rails' labels and their
/// numbers still fit on one row.
pub const CONTROLS_MIN_WIDTH: f32 = 240.0;
/// The widest the controls panel can be dragged, in points (less in a window too small for it:
/// see [`controls_max_width`]).
pub const CONTROLS_MAX_WIDTH: f32 = 600.0;
/// The plots panel's width, in points.
pub const PLOTS_WIDTH: f32 = 360.0;

/// The window layout the app remembers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Layout {
    /// The controls panel's width, in points, as the user last dragged it.
    pub controls_width: f32,
}

impl Default for Layout {
    fn default() -> Self {
        Self {
            controls_width: CONTROLS_WIDTH,
        }
    }
}

impl Layout {
    /// The controls panel's width to start a frame with in a window `window_width` wide: the
    /// remembered width, within the panel's range (a stored value out of range, or not a
    /// number, comes back in range).
    #[must_use]
    pub fn controls_width_in(&self, window_width: f32) -> f32 {
        let width = if self.controls_width.is_finite() {
            self.controls_width
        } else {
            CONTROLS_WIDTH
        };
        width.clamp(CONTROLS_MIN_WIDTH, controls_max_width(window_width))
    }
}

/// The widest the controls panel may be in a window `window_width` wide: [`CONTROLS_MAX_WIDTH`],
/// but never more than a third of the window, so that the viewport keeps its half (never less
/// than [`CONTROLS_MIN_WIDTH`]).
#[must_use]
pub fn controls_max_width(window_width: f32) -> f32 {
    (window_width / 3.0).clamp(CONTROLS_MIN_WIDTH, CONTROLS_MAX_WIDTH)
}

/// Whether a window `width` points wide, with the controls panel `controls_width` wide, is too
/// narrow for the controls, the viewport and the plots side by side with the viewport at least
/// half the window: then the plots are a tab beside the viewport.
#[must_use]
pub fn is_narrow(width: f32, controls_width: f32) -> bool {
    width - controls_width - PLOTS_WIDTH < 0.5 * width
}

#[cfg(test)]
mod tests {
    use super::{CONTROLS_MAX_WIDTH, CONTROLS_MIN_WIDTH, Layout, controls_max_width, is_narrow};

    #[test]
    fn a_stored_width_comes_back_within_the_panels_range() {
        for (stored, window, expected) in [
            (300.0, 1400.0, 300.0),
            (10.0, 1400.0, CONTROLS_MIN_WIDTH),
            (5000.0, 3000.0, CONTROLS_MAX_WIDTH),
            // A third of a 900-point window.
            (500.0, 900.0, 300.0),
            (f32::NAN, 1400.0, 270.0),
        ] {
            let layout = Layout {
                controls_width: stored,
            };
            let width = layout.controls_width_in(window);
            assert!(
                (width - expected).abs() < 1e-3,
                "{stored} in {window}: {width}"
            );
        }
        assert!((controls_max_width(400.0) - CONTROLS_MIN_WIDTH).abs() < 1e-6);
    }

    #[test]
    fn a_wider_controls_panel_makes_the_window_narrow_sooner() {
        assert!(!is_narrow(1400.0, 270.0));
        assert!(is_narrow(1400.0, 400.0));
        assert!(is_narrow(900.0, 270.0));
    }
}
