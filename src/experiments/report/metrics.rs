//! How far an image lies from the f64 reference, in 8-bit units: RMSE, max abs error, PSNR and
//! the share of values off by more than 1 LSB, over the whole image or the specular part alone.

use rayon::prelude::*;

use crate::cpu::reference::ReferenceImage;

/// Error figures of one image against the reference, in 8-bit units.
///
/// Over zero compared values (an empty image, no floor pixels) every figure reports "no error":
/// `rmse` and `max_abs` 0, `psnr_db` infinite, `share_over_1_lsb` 0.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ErrorMetrics {
    /// Root mean square of the differences.
    pub rmse: f64,
    /// Largest absolute difference.
    pub max_abs: f64,
    /// Peak signal-to-noise ratio with peak 255: `20 log10(255 / rmse)`; [`f64::INFINITY`] when
    /// `rmse` is 0 (the CSV writes it as `inf`).
    pub psnr_db: f64,
    /// Fraction (0 to 1) of the compared channel values off by more than 1 LSB.
    pub share_over_1_lsb: f64,
}

// An error exactly at 1 LSB is computed from a reference like k / 255 × 255, which may land a
// rounding step above 1; that slack keeps such a value on the "within 1 LSB" side.
const LSB_SLACK: f64 = 1e-9;

/// Running sums of one comparison. Rows are summed separately and then in row order, so the
/// figures do not depend on how rayon splits the work.
#[derive(Clone, Copy, Default)]
struct Accumulator {
    count: usize,
    sum_sq: f64,
    max_abs: f64,
    over_1_lsb: usize,
}

impl Accumulator {
    fn add(&mut self, diff: f64) {
        let a = diff.abs();
        self.count += 1;
        self.sum_sq += diff * diff;
        self.max_abs = self.max_abs.max(a);
        if a > 1.0 + LSB_SLACK {
            self.over_1_lsb += 1;
        }
    }

    fn merge(mut self, other: Self) -> Self {
        self.count += other.count;
        self.sum_sq += other.sum_sq;
        self.max_abs = self.max_abs.max(other.max_abs);
        self.over_1_lsb += other.over_1_lsb;
        self
    }

    fn metrics(self) -> ErrorMetrics {
        if self.count == 0 {
            return ErrorMetrics {
                psnr_db: f64::INFINITY,
                ..ErrorMetrics::default()
            };
        }
        let rmse = (self.sum_sq / self.count as f64).sqrt();
        ErrorMetrics {
            rmse,
            max_abs: self.max_abs,
            psnr_db: psnr_db(rmse),
            share_over_1_lsb: self.over_1_lsb as f64 / self.count as f64,
        }
    }
}

/// PSNR in dB for an RMSE in 8-bit units, peak 255; [`f64::INFINITY`] for an RMSE of 0.
#[must_use]
pub fn psnr_db(rmse: f64) -> f64 {
    if rmse == 0.0 {
        f64::INFINITY
    } else {
        20.0 * (255.0 / rmse).log10()
    }
}

/// Full image (RGB of all pixels; alpha ignored) against `reference.color` scaled by 255 and not
/// quantized: the reference is continuous, so even a perfectly rounded image shows up to 0.5.
///
/// # Panics
/// If the image and the reference differ in size.
#[must_use]
pub fn full_image_error(image: &image::RgbaImage, reference: &ReferenceImage) -> ErrorMetrics {
    assert_eq!(
        image.dimensions(),
        (reference.width, reference.height),
        "image and reference differ in size"
    );
    let width = reference.width as usize;
    assert_eq!(
        reference.color.len(),
        width * reference.height as usize,
        "reference colour buffer does not match its size"
    );
    if reference.color.is_empty() {
        return Accumulator::default().metrics();
    }
    let rows: Vec<Accumulator> = image
        .as_raw()
        .par_chunks(width * 4)
        .zip(reference.color.par_chunks(width))
        .map(|(pixels, expected)| {
            let mut acc = Accumulator::default();
            for (pixel, want) in pixels.chunks_exact(4).zip(expected) {
                for k in 0..3 {
                    acc.add(f64::from(pixel[k]) - want[k] * 255.0);
                }
            }
            acc
        })
        .collect();
    rows.into_iter()
        .fold(Accumulator::default(), Accumulator::merge)
        .metrics()
}

/// The specular part alone: `specular` is the variant's per-pixel specular contribution in
/// [0, 1] units (row-major, as the caller recovered it), compared with `reference.specular`
/// over the floor pixels only, both scaled by 255. Off the floor neither has a specular term,
/// so counting those pixels would only dilute the figures.
///
/// # Panics
/// If `specular`, `reference.specular` and `reference.floor` differ in length.
#[must_use]
pub fn specular_error(specular: &[f64], reference: &ReferenceImage) -> ErrorMetrics {
    assert_eq!(
        specular.len(),
        reference.specular.len(),
        "specular buffer and reference differ in size"
    );
    assert_eq!(
        reference.floor.len(),
        reference.specular.len(),
        "reference floor mask does not match its specular buffer"
    );
    if specular.is_empty() {
        return Accumulator::default().metrics();
    }
    // Rows when the size is consistent; any chunking gives the same sums in the same order.
    let chunk = (reference.width as usize).max(1);
    let rows: Vec<Accumulator> = specular
        .par_chunks(chunk)
        .zip(reference.specular.par_chunks(chunk))
        .zip(reference.floor.par_chunks(chunk))
        .map(|((got, want), floor)| {
            let mut acc = Accumulator::default();
            for ((g, w), &on_floor) in got.iter().zip(want).zip(floor) {
                if on_floor {
                    acc.add((g - w) * 255.0);
                }
            }
            acc
        })
        .collect();
    rows.into_iter()
        .fold(Accumulator::default(), Accumulator::merge)
        .metrics()
}
