//! A mip chain and a CPU trilinear sampler that mirror the GPU's.
//!
//! The GPU floor samples its texture with repeat addressing, linear magnification and
//! minification and linear mipmap filtering. The CPU reference renderer must see the same
//! colours, so this module builds the same mip levels and filters them the same way: bilinear
//! within each of the two nearest levels, then a lerp between them by the fractional LOD.

use image::RgbaImage;

use crate::scene::ColorMode;

/// How texel bytes map to the values that lighting uses ("shading space").
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ColorSpace {
    /// Texel values are used as stored: byte / 255, like an `Rgba8Unorm` texture.
    #[default]
    Stored,
    /// Texels are sRGB-encoded and decoded to linear before filtering, like an
    /// `Rgba8UnormSrgb` texture. Alpha is always linear.
    Srgb,
}

impl ColorSpace {
    /// The floor's colour space for a scene's colour mode.
    #[must_use]
    pub fn of_mode(mode: ColorMode) -> Self {
        match mode {
            ColorMode::Legacy => Self::Stored,
            ColorMode::Srgb => Self::Srgb,
        }
    }
}

// The transfer functions are the shading mirror's: one definition for the whole tool.
pub use crate::shading::{linear_to_srgb, srgb_to_linear};

/// The 256 byte values decoded from sRGB, computed once: decoding is the hot path of both the
/// box filter and the sampler.
fn srgb_lut() -> &'static [f64; 256] {
    static LUT: std::sync::OnceLock<[f64; 256]> = std::sync::OnceLock::new();
    LUT.get_or_init(|| std::array::from_fn(|i| srgb_to_linear(i as f64 / 255.0)))
}

/// Quantises a value in 0..1 to a byte, rounding to nearest.
fn quantise(v: f64) -> u8 {
    (v.clamp(0.0, 1.0) * 255.0).round() as u8
}

/// A texture and its mip levels, level 0 first, down to 1×1.
#[derive(Clone, Debug, PartialEq)]
pub struct MipChain {
    /// The levels: level 0 is the base image, each next one half the size (at least 1).
    pub levels: Vec<RgbaImage>,
}

impl MipChain {
    /// Builds the chain from `base`, box-filtering each level from the one above in `space`.
    ///
    /// Each level is `max(1, floor(previous / 2))` along each axis, and each of its texels
    /// averages the 2×2 texels above it; where the level above is one texel thick, the
    /// missing neighbour is clamped to the edge. For [`ColorSpace::Srgb`] the colour channels
    /// are averaged in linear light and re-encoded (rounding); alpha, and every channel for
    /// [`ColorSpace::Stored`], is averaged as stored. An empty base gives a one-level chain.
    #[must_use]
    pub fn new(base: &RgbaImage, space: ColorSpace) -> MipChain {
        let mut levels = vec![base.clone()];
        loop {
            let prev = &levels[levels.len() - 1];
            let (w, h) = prev.dimensions();
            if (w <= 1 && h <= 1) || w == 0 || h == 0 {
                break;
            }
            let next = downsample(prev, space);
            levels.push(next);
        }
        MipChain { levels }
    }

    /// Samples the chain at `u`, `v` (repeat addressing) and level of detail `lod`, returning
    /// RGBA in shading space: byte / 255 for [`ColorSpace::Stored`], linear for
    /// [`ColorSpace::Srgb`] (alpha byte / 255 in both).
    ///
    /// Texel centres lie at `(i + 0.5) / width`; `u = 0` is the left edge and `v = 0` the
    /// first image row. `lod` is clamped to `0..=levels - 1` (NaN counts as 0); the two
    /// nearest levels are each filtered bilinearly, the 4 texels decoded first as hardware
    /// does, and the results are lerped by the fraction of `lod`. Pass the `space` the chain
    /// was built in. An empty texture (or chain) samples as transparent black.
    #[must_use]
    pub fn sample(&self, u: f64, v: f64, lod: f64, space: ColorSpace) -> [f64; 4] {
        // `levels` is public, so an empty chain is possible; it samples like an empty image.
        let Some(last) = self.levels.len().checked_sub(1) else {
            return [0.0; 4];
        };
        let lod = if lod.is_nan() {
            0.0
        } else {
            lod.clamp(0.0, last as f64)
        };
        let l0 = lod.floor();
        let t = lod - l0;
        let l0 = l0 as usize;
        let a = bilinear(&self.levels[l0], u, v, space);
        if t <= 0.0 {
            return a;
        }
        let b = bilinear(&self.levels[(l0 + 1).min(last)], u, v, space);
        std::array::from_fn(|k| a[k] + (b[k] - a[k]) * t)
    }

    /// The GPU's level of detail for the screen-space derivatives of the texture coordinate:
    /// `log2(max(|(du/dx, dv/dx)|, |(du/dy, dv/dy)|))` with the derivatives scaled from uv
    /// units to texels of level 0.
    ///
    /// The result is not clamped (zero derivatives, or an empty texture, give −∞);
    /// [`MipChain::sample`] clamps it.
    #[must_use]
    pub fn lod_from_derivatives(&self, dudx: f64, dvdx: f64, dudy: f64, dvdy: f64) -> f64 {
        let (w, h) = self.levels.first().map_or((0, 0), RgbaImage::dimensions);
        let (w, h) = (f64::from(w), f64::from(h));
        let rho_x = (dudx * w).hypot(dvdx * h);
        let rho_y = (dudy * w).hypot(dvdy * h);
        rho_x.max(rho_y).log2()
    }

    /// The bytes that all levels take together.
    #[must_use]
    pub fn byte_size(&self) -> usize {
        self.levels.iter().map(|l| l.as_raw().len()).sum()
    }
}

/// One texel in shading space.
fn fetch(img: &RgbaImage, x: u32, y: u32, space: ColorSpace) -> [f64; 4] {
    let p = img.get_pixel(x, y).0;
    let alpha = f64::from(p[3]) / 255.0;
    match space {
        ColorSpace::Stored => [
            f64::from(p[0]) / 255.0,
            f64::from(p[1]) / 255.0,
            f64::from(p[2]) / 255.0,
            alpha,
        ],
        ColorSpace::Srgb => {
            let lut = srgb_lut();
            [
                lut[usize::from(p[0])],
                lut[usize::from(p[1])],
                lut[usize::from(p[2])],
                alpha,
            ]
        }
    }
}

/// Bilinear filtering of one level with repeat addressing.
fn bilinear(img: &RgbaImage, u: f64, v: f64, space: ColorSpace) -> [f64; 4] {
    let (w, h) = img.dimensions();
    if w == 0 || h == 0 {
        return [0.0; 4];
    }
    // Texel centres sit at half-integers, so shift by half a texel to find the 2×2 footprint.
    let x = u * f64::from(w) - 0.5;
    let y = v * f64::from(h) - 0.5;
    let (x0, y0) = (x.floor(), y.floor());
    let (fx, fy) = (x - x0, y - y0);
    let wrap = |i: f64, n: u32| -> (u32, u32) {
        // Casting a huge or NaN float saturates, which is harmless here: it still wraps.
        let i = i as i64;
        let n = i64::from(n);
        (i.rem_euclid(n) as u32, (i + 1).rem_euclid(n) as u32)
    };
    let (xa, xb) = wrap(x0, w);
    let (ya, yb) = wrap(y0, h);
    let p00 = fetch(img, xa, ya, space);
    let p10 = fetch(img, xb, ya, space);
    let p01 = fetch(img, xa, yb, space);
    let p11 = fetch(img, xb, yb, space);
    std::array::from_fn(|k| {
        let top = p00[k] + (p10[k] - p00[k]) * fx;
        let bottom = p01[k] + (p11[k] - p01[k]) * fx;
        top + (bottom - top) * fy
    })
}

/// The next mip level: a 2×2 box filter in `space`, neighbours clamped at the edges.
fn downsample(src: &RgbaImage, space: ColorSpace) -> RgbaImage {
    let (w, h) = src.dimensions();
    let (nw, nh) = ((w / 2).max(1), (h / 2).max(1));
    let lut = srgb_lut();
    RgbaImage::from_fn(nw, nh, |i, j| {
        let xs = [2 * i, (2 * i + 1).min(w - 1)];
        let ys = [2 * j, (2 * j + 1).min(h - 1)];
        let texels = [
            src.get_pixel(xs[0], ys[0]).0,
            src.get_pixel(xs[1], ys[0]).0,
            src.get_pixel(xs[0], ys[1]).0,
            src.get_pixel(xs[1], ys[1]).0,
        ];
        let mut out = [0u8; 4];
        for (k, o) in out.iter_mut().enumerate() {
            let linear = space == ColorSpace::Srgb && k < 3;
            *o = if linear {
                let sum: f64 = texels.iter().map(|t| lut[usize::from(t[k])]).sum();
                quantise(linear_to_srgb(sum / 4.0))
            } else {
                // Integer average, rounding half up: what a byte-exact box filter gives.
                let sum: u32 = texels.iter().map(|t| u32::from(t[k])).sum();
                ((sum + 2) / 4) as u8
            };
        }
        image::Rgba(out)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: [f64; 4], b: [f64; 4], tol: f64) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
    }

    fn checkerboard(w: u32, h: u32) -> RgbaImage {
        RgbaImage::from_fn(w, h, |x, y| {
            if (x + y) % 2 == 0 {
                image::Rgba([0, 0, 0, 255])
            } else {
                image::Rgba([255, 255, 255, 255])
            }
        })
    }

    #[test]
    fn level_sizes_handle_odd_and_non_square() {
        let chain = MipChain::new(&RgbaImage::new(13, 5), ColorSpace::Stored);
        let dims: Vec<_> = chain.levels.iter().map(RgbaImage::dimensions).collect();
        assert_eq!(dims, vec![(13, 5), (6, 2), (3, 1), (1, 1)]);
        let chain = MipChain::new(&RgbaImage::new(1, 8), ColorSpace::Srgb);
        let dims: Vec<_> = chain.levels.iter().map(RgbaImage::dimensions).collect();
        assert_eq!(dims, vec![(1, 8), (1, 4), (1, 2), (1, 1)]);
        assert_eq!(chain.byte_size(), (8 + 4 + 2 + 1) * 4);
    }

    #[test]
    fn constant_colour_samples_to_itself() {
        let c = [200u8, 100, 30, 255];
        let img = RgbaImage::from_pixel(16, 8, image::Rgba(c));
        for space in [ColorSpace::Stored, ColorSpace::Srgb] {
            let chain = MipChain::new(&img, space);
            let expected = fetch(&img, 0, 0, space);
            for (u, v, lod) in [
                (0.0, 0.0, 0.0),
                (0.37, -2.9, 1.5),
                (12.3, 4.1, 9.0),
                (0.5, 0.5, -3.0),
            ] {
                let s = chain.sample(u, v, lod, space);
                assert!(close(s, expected, 1e-12), "{space:?} {u} {v} {lod}: {s:?}");
            }
        }
        // Srgb shading space is linear light.
        let s = MipChain::new(&img, ColorSpace::Srgb).sample(0.3, 0.3, 0.0, ColorSpace::Srgb);
        assert!((s[0] - srgb_to_linear(200.0 / 255.0)).abs() < 1e-12);
    }

    #[test]
    fn checkerboard_top_level_is_grey() {
        let chain = MipChain::new(&checkerboard(8, 8), ColorSpace::Stored);
        let top = chain.levels.last().map(|l| l.get_pixel(0, 0).0);
        assert_eq!(top, Some([128, 128, 128, 255]));
        let chain = MipChain::new(&checkerboard(8, 8), ColorSpace::Srgb);
        let top = chain.levels.last().map(|l| l.get_pixel(0, 0).0);
        assert_eq!(top, Some([188, 188, 188, 255]));
    }

    #[test]
    fn srgb_box_filter_of_black_and_white() {
        let img = RgbaImage::from_fn(2, 1, |x, _| {
            image::Rgba(if x == 0 {
                [0, 0, 0, 0]
            } else {
                [255, 255, 255, 255]
            })
        });
        let chain = MipChain::new(&img, ColorSpace::Srgb);
        // Clamping duplicates the single row, so this averages black and white equally.
        let p = chain.levels[1].get_pixel(0, 0).0;
        assert_eq!(p, [188, 188, 188, 128]);
        let stored = MipChain::new(&img, ColorSpace::Stored);
        assert_eq!(stored.levels[1].get_pixel(0, 0).0, [128, 128, 128, 128]);
    }

    #[test]
    fn texel_centre_at_lod_zero_is_exact() {
        let img = RgbaImage::from_fn(5, 3, |x, y| {
            image::Rgba([x as u8 * 50, y as u8 * 90, 7, 200])
        });
        for space in [ColorSpace::Stored, ColorSpace::Srgb] {
            let chain = MipChain::new(&img, space);
            for (x, y) in [(0, 0), (4, 2), (2, 1)] {
                let u = (f64::from(x) + 0.5) / 5.0;
                let v = (f64::from(y) + 0.5) / 3.0;
                let s = chain.sample(u, v, 0.0, space);
                assert!(
                    close(s, fetch(&img, x, y, space), 1e-12),
                    "{space:?} {x},{y}"
                );
            }
        }
    }

    #[test]
    fn repeat_wraps() {
        let img = RgbaImage::from_fn(7, 4, |x, y| {
            image::Rgba([x as u8 * 30, y as u8 * 60, 90, 255])
        });
        let chain = MipChain::new(&img, ColorSpace::Srgb);
        for (u, v, lod) in [(0.01, 0.99, 0.0), (0.3, 0.7, 0.4), (0.999, 0.0, 1.7)] {
            let a = chain.sample(u, v, lod, ColorSpace::Srgb);
            for (du, dv) in [(1.0, 0.0), (0.0, 1.0), (-3.0, 5.0)] {
                let b = chain.sample(u + du, v + dv, lod, ColorSpace::Srgb);
                assert!(close(a, b, 1e-9), "{u}+{du}, {v}+{dv}: {a:?} vs {b:?}");
            }
        }
        // At u = 0 the footprint straddles the edge: half the last column, half the first.
        let s = chain.sample(0.0, 0.5 / 4.0, 0.0, ColorSpace::Stored);
        let expected = 90.0 / 255.0; // The mean of 0 and 180.
        assert!((s[0] - expected).abs() < 1e-12, "{s:?}");
    }

    #[test]
    fn lod_lerps_between_levels() {
        let chain = MipChain::new(&checkerboard(4, 4), ColorSpace::Stored);
        let u = 0.5 / 4.0;
        let l0 = chain.sample(u, u, 0.0, ColorSpace::Stored)[0];
        let l2 = chain.sample(u, u, 2.0, ColorSpace::Stored)[0];
        let mid = chain.sample(u, u, 0.5, ColorSpace::Stored)[0];
        let l1 = chain.sample(u, u, 1.0, ColorSpace::Stored)[0];
        assert!((l0 - 0.0).abs() < 1e-12);
        assert!((l2 - 128.0 / 255.0).abs() < 1e-12);
        assert!((mid - f64::midpoint(l0, l1)).abs() < 1e-12);
        // Beyond the top the LOD clamps.
        assert!((chain.sample(u, u, 40.0, ColorSpace::Stored)[0] - l2).abs() < 1e-12);
    }

    #[test]
    fn lod_follows_the_longer_derivative() {
        let chain = MipChain::new(&RgbaImage::new(256, 128), ColorSpace::Stored);
        // One texel per pixel.
        assert!((chain.lod_from_derivatives(1.0 / 256.0, 0.0, 0.0, 1.0 / 128.0)).abs() < 1e-12);
        // Four texels per pixel along y dominates.
        let lod = chain.lod_from_derivatives(1.0 / 256.0, 0.0, 0.0, 4.0 / 128.0);
        assert!((lod - 2.0).abs() < 1e-12);
        // Diagonal: length of (3, 4) texels = 5.
        let lod = chain.lod_from_derivatives(3.0 / 256.0, 4.0 / 128.0, 0.0, 0.0);
        assert!((lod - 5f64.log2()).abs() < 1e-12);
        let zero = chain.lod_from_derivatives(0.0, 0.0, 0.0, 0.0);
        assert!(zero.is_infinite() && zero < 0.0);
    }

    #[test]
    fn empty_textures_do_not_panic() {
        let chain = MipChain::new(&RgbaImage::new(0, 0), ColorSpace::Srgb);
        assert_eq!(chain.levels.len(), 1);
        assert!(close(
            chain.sample(0.5, 0.5, 0.0, ColorSpace::Srgb),
            [0.0; 4],
            0.0
        ));
        let empty = MipChain { levels: Vec::new() };
        assert!(close(
            empty.sample(0.5, 0.5, 2.0, ColorSpace::Stored),
            [0.0; 4],
            0.0
        ));
        assert_eq!(empty.byte_size(), 0);
        assert!(empty.lod_from_derivatives(0.1, 0.0, 0.0, 0.1).is_infinite());
    }

    #[test]
    fn srgb_functions_round_trip() {
        for i in 0..=255 {
            let c = f64::from(i) / 255.0;
            assert!((linear_to_srgb(srgb_to_linear(c)) - c).abs() < 1e-12);
        }
        assert!((srgb_to_linear(0.5) - 0.214_041_140_5).abs() < 1e-9);
    }
}
