//! The viewport's preview during a drag: while a slider, the shininess rail, an orbit or the
//! wipe divider is dragged, the view renders at a reduced scale chosen so that its GPU time
//! stays within a share of the UI's frame, and at full size again on the frame the drag ends.
//!
//! Why: without a GPU the rasterizer's time grows with the pixels, and a full-size viewport
//! render is several times the UI's own frame on lavapipe, so every drag frame waited on it.
//! Exports, screenshots and the report never go through the preview: they render at their own
//! size (`Viewport::render_offscreen`, the report's own targets).

/// Share of the UI's last frame interval the viewport's GPU time may take while dragging.
pub const PREVIEW_BUDGET: f64 = 0.15;
/// The smallest scale per axis: coarser, a highlight cannot be followed at all.
pub const MIN_PREVIEW_SCALE: f64 = 0.25;
/// Scales are multiples of this, so that a drag renders at one size throughout (a new size is a
/// new target).
const SCALE_STEP: f64 = 0.125;
/// The scale when nothing has been timed yet.
const UNTIMED_SCALE: f64 = 0.5;

/// The scale per axis for the frames of a drag that starts now: 1 when a full-size render at
/// `ms_per_pixel` (the last full-size render's time over its pixels) fits [`PREVIEW_BUDGET`] of
/// `frame_ms`, else the largest multiple of 1/8 that does, never below [`MIN_PREVIEW_SCALE`].
/// The GPU time of a floor render is close to proportional to its pixels, so the time at scale
/// s is s² of the full one.
#[must_use]
pub fn preview_scale(ms_per_pixel: Option<f64>, full_pixels: [u32; 2], frame_ms: f64) -> f64 {
    let Some(rate) = ms_per_pixel.filter(|r| r.is_finite() && *r > 0.0) else {
        return UNTIMED_SCALE;
    };
    let full_ms = rate * f64::from(full_pixels[0]) * f64::from(full_pixels[1]);
    let budget_ms = PREVIEW_BUDGET * frame_ms.max(0.0);
    if full_ms <= budget_ms {
        return 1.0;
    }
    let scale = (budget_ms / full_ms).sqrt();
    ((scale / SCALE_STEP).floor() * SCALE_STEP).clamp(MIN_PREVIEW_SCALE, 1.0)
}

/// The render size at `scale` of `full_pixels`, at least 1 × 1.
#[must_use]
pub fn preview_pixels(full_pixels: [u32; 2], scale: f64) -> [u32; 2] {
    full_pixels.map(|p| ((f64::from(p) * scale).round() as u32).max(1))
}

#[cfg(test)]
mod tests {
    // The scales are multiples of 1/8 and compared exactly on purpose.
    #![allow(clippy::float_cmp)]
    use super::*;

    #[test]
    fn a_render_within_the_budget_is_not_reduced() {
        // 1e-6 ms a pixel at 1000 × 500: 0.5 ms, within 15 % of a 16.7 ms frame.
        assert_eq!(preview_scale(Some(1e-6), [1000, 500], 16.7), 1.0);
    }

    #[test]
    fn the_scale_brings_the_render_within_the_budget_in_eighths() {
        // 1e-4 ms a pixel at 1000 × 500: 50 ms full, a budget of 0.15 × 400 = 60 ms: fits.
        assert_eq!(preview_scale(Some(1e-4), [1000, 500], 400.0), 1.0);
        // At a frame of 100 ms the budget is 15 ms: s = sqrt(15 / 50) = 0.548, down to 0.5.
        let scale = preview_scale(Some(1e-4), [1000, 500], 100.0);
        assert_eq!(scale, 0.5);
        let [w, h] = preview_pixels([1000, 500], scale);
        assert!(1e-4 * f64::from(w * h) <= 15.0, "{w}×{h}");
        // Far over the budget: never below a quarter per axis.
        assert_eq!(
            preview_scale(Some(1.0), [1000, 500], 16.7),
            MIN_PREVIEW_SCALE
        );
    }

    #[test]
    fn an_untimed_or_broken_time_takes_half_size() {
        assert_eq!(preview_scale(None, [800, 600], 16.7), UNTIMED_SCALE);
        assert_eq!(
            preview_scale(Some(f64::NAN), [800, 600], 16.7),
            UNTIMED_SCALE
        );
        assert_eq!(preview_scale(Some(0.0), [800, 600], 16.7), UNTIMED_SCALE);
    }

    #[test]
    fn preview_pixels_round_and_stay_at_least_one() {
        assert_eq!(preview_pixels([801, 600], 0.5), [401, 300]);
        assert_eq!(preview_pixels([1, 1], 0.25), [1, 1]);
    }
}
