//! A procedural wooden-plank floor texture.
//!
//! The floor is textured with a tile that repeats in both directions, so everything here is
//! built to wrap: the plank rows are bands of the tile's height, the plank ends wrap around its
//! width, and the noise that spans several planks is periodic over the tile. The grain inside a
//! plank is computed in that plank's own coordinates, which are continuous across the tile's
//! edge, so it needs no periodicity of its own.
//!
//! The grain models a board sawn from a log: the growth rings are cylinders around the pith,
//! and the board's face cuts them at a slowly changing depth, which draws the long arches
//! ("cathedrals") of flat-sawn wood; boards cut far from the pith show straight stripes. Warp
//! noise makes the rings wander, knots push them aside, and fine stretched noise adds fibres
//! and pores.
//!
//! Everything is deterministic: the only randomness is a hash of fixed seeds.

use image::RgbaImage;
use rand_core::{Rng as _, SeedableRng as _};
use rand_xoshiro::SplitMix64;
use rayon::prelude::*;

/// Edge length in texels of the wood texture the app embeds.
pub const WOOD_SIZE: u32 = 1024;

/// Plank rows across the tile's height. With the chapter's 20-unit floor and 10× repeat a
/// tile is 2 units, so boards are 0.25 wide and (mostly two to a row) about 0.7 to 1.3 long:
/// plausible floorboards, and enough different boards per tile to hide the repeat.
const ROWS: usize = 8;

/// The one seed that everything derives from.
const SEED: u64 = 0x00C0_FFEE_B0A4_D5ED;

/// A lattice period large enough that plank-local noise never wraps.
const UNBOUNDED: i64 = i64::MAX;

/// Generates the wooden-floor texture: `size`×`size` texels, sRGB-encoded, opaque.
///
/// The planks run along the image's x axis (texture u). The result tiles seamlessly in both
/// directions and is the same on every call for a given `size` (another platform's libm `exp`
/// or `hypot` could move a rare texel by one step). Features are laid out in fractions of the
/// tile, so other sizes show the same floor at another resolution (below about 512 the finest
/// fibres start to alias).
#[must_use]
pub fn generate_wood(size: u32) -> RgbaImage {
    let mut img = RgbaImage::new(size, size);
    if size == 0 {
        // Nothing to draw, and a zero chunk length below would panic.
        return img;
    }
    let layout = Layout::new();
    let texel = 1.0 / f64::from(size);
    let row_len = size as usize * 4;
    img.par_chunks_mut(row_len)
        .enumerate()
        .for_each(|(j, row)| {
            let y = (j as f64 + 0.5) * texel;
            for (i, px) in row.chunks_exact_mut(4).enumerate() {
                let x = (i as f64 + 0.5) * texel;
                let c = layout.shade(x, y, texel);
                for (dst, v) in px.iter_mut().zip(c) {
                    *dst = to_byte(v);
                }
                px[3] = 255;
            }
        });
    img
}

/// Quantises a colour value in 0..1 to a byte, rounding.
fn to_byte(v: f64) -> u8 {
    (v.clamp(0.0, 1.0) * 255.0).round() as u8
}

// ---------------------------------------------------------------------------------------------
// Hashing and noise.

/// The `SplitMix64` finaliser: a cheap, well-mixing 64-bit bijection.
fn mix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A pseudo-random value in −1..1 for a lattice point.
fn lattice(ix: i64, iy: i64, seed: u32) -> f64 {
    // Reinterpreting the signed coordinates as bits is intended: only their identity matters.
    // One finaliser over a linear combination is enough for value noise and a third of the
    // cost of chaining one per coordinate.
    let h = mix64(
        (ix as u64)
            .wrapping_mul(0x9E37_79B9_7F4A_7C15)
            .wrapping_add((iy as u64).wrapping_mul(0xC2B2_AE3D_27D4_EB4F))
            .wrapping_add(u64::from(seed).wrapping_mul(0x1656_67B1_9E37_79F9))
            ^ SEED,
    );
    (h >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

/// Quintic fade: C2-continuous, so the noise has no visible lattice creases.
fn fade(t: f64) -> f64 {
    t * t * t * (t * (t * 6.0 - 15.0) + 10.0)
}

/// 2D value noise in −1..1 whose lattice repeats every `period` cells in x and y.
fn value_noise(x: f64, y: f64, period: [i64; 2], seed: u32) -> f64 {
    let (x0, y0) = (x.floor(), y.floor());
    let (fx, fy) = (fade(x - x0), fade(y - y0));
    let (ix, iy) = (x0 as i64, y0 as i64);
    let (ix0, ix1) = (ix.rem_euclid(period[0]), (ix + 1).rem_euclid(period[0]));
    let (iy0, iy1) = (iy.rem_euclid(period[1]), (iy + 1).rem_euclid(period[1]));
    let a = lerp(lattice(ix0, iy0, seed), lattice(ix1, iy0, seed), fx);
    let b = lerp(lattice(ix0, iy1, seed), lattice(ix1, iy1, seed), fx);
    lerp(a, b, fy)
}

/// Fractal sum of `octaves` octaves of value noise, normalised to about −1..1.
///
/// Each octave doubles the frequency and the lattice period together, so a periodic base
/// stays periodic over the same domain.
fn fbm(x: f64, y: f64, octaves: u32, period: [i64; 2], seed: u32) -> f64 {
    let (mut sum, mut amp, mut norm, mut f) = (0.0, 1.0, 0.0, 1.0);
    let mut p = period;
    for o in 0..octaves {
        sum += amp * value_noise(x * f, y * f, p, seed.wrapping_add(o * 0x9E37));
        norm += amp;
        amp *= 0.5;
        f *= 2.0;
        p = [p[0].saturating_mul(2), p[1].saturating_mul(2)];
    }
    sum / norm
}

/// Plank-local noise: no wrap is needed because a plank's coordinates are continuous.
fn noise(x: f64, y: f64, seed: u32) -> f64 {
    value_noise(x, y, [UNBOUNDED; 2], seed)
}

/// Plank-local fractal noise.
fn fbm_local(x: f64, y: f64, octaves: u32, seed: u32) -> f64 {
    fbm(x, y, octaves, [UNBOUNDED; 2], seed)
}

fn lerp(a: f64, b: f64, t: f64) -> f64 {
    a + (b - a) * t
}

fn lerp3(a: [f64; 3], b: [f64; 3], t: f64) -> [f64; 3] {
    [
        lerp(a[0], b[0], t),
        lerp(a[1], b[1], t),
        lerp(a[2], b[2], t),
    ]
}

fn scale3(a: [f64; 3], s: f64) -> [f64; 3] {
    [a[0] * s, a[1] * s, a[2] * s]
}

fn smoothstep(e0: f64, e1: f64, x: f64) -> f64 {
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// A small deterministic generator for the layout (`SplitMix64`).
struct Rng(SplitMix64);

impl Rng {
    fn new(seed: u64) -> Self {
        Self(SplitMix64::seed_from_u64(seed))
    }

    fn next_u64(&mut self) -> u64 {
        self.0.next_u64()
    }

    /// Uniform in 0..1.
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lerp(lo, hi, self.unit())
    }

    fn seed(&mut self) -> u32 {
        (self.next_u64() >> 32) as u32
    }
}

// ---------------------------------------------------------------------------------------------
// Layout.

/// A knot: where a branch grew through the board.
struct Knot {
    /// Centre along the plank, tile units from the plank's start.
    along: f64,
    /// Centre across the plank, tile units from its centre line.
    across: f64,
    /// Half-width across the plank, tile units; knots are stretched along the grain.
    radius: f64,
}

/// Everything that makes one board look unlike its neighbours.
struct Plank {
    seed: u32,
    /// Multiplies the base colours: brightness and a warm/red shift.
    tint: [f64; 3],
    /// Across position of the log's pith relative to the centre line (tile units).
    pith_across: f64,
    /// Depth of the pith below the face at the plank's middle (tile units).
    pith_depth: f64,
    /// Change of that depth per tile unit along the plank: draws the cathedral arches.
    taper: f64,
    /// Mean distance between growth rings (tile units).
    ring_spacing: f64,
    /// How dark the latewood bands are, 0..1.
    ring_contrast: f64,
    knots: Vec<Knot>,
}

/// One row of planks: the joint positions (ascending, all within one tile width of the
/// first) and the plank that starts at each.
struct Row {
    joints: Vec<f64>,
    planks: Vec<Plank>,
}

struct Layout {
    rows: Vec<Row>,
}

/// Distance between two positions on the unit circle.
fn wrap_dist(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(1.0);
    d.min(1.0 - d)
}

impl Plank {
    fn new(rng: &mut Rng, length: f64) -> Self {
        let width = 1.0 / ROWS as f64;
        // Mostly mid browns, a few boards clearly lighter or darker, as in a real floor.
        let pick = rng.unit();
        let brightness = if pick < 0.18 {
            rng.range(0.68, 0.8)
        } else if pick > 0.85 {
            rng.range(1.08, 1.16)
        } else {
            rng.range(0.86, 1.04)
        };
        let warmth = rng.unit();
        let tint = scale3(
            lerp3([1.03, 1.0, 0.94], [1.02, 0.93, 0.84], warmth),
            brightness,
        );
        // Flat-sawn boards show arches; boards cut far from the pith show straight stripes.
        let (pith_across, pith_depth, taper) = if rng.unit() < 0.7 {
            (
                rng.range(-0.35, 0.35) * width,
                rng.range(0.05, 0.16),
                rng.range(0.02, 0.06) * if rng.unit() < 0.5 { -1.0 } else { 1.0 },
            )
        } else {
            let side = if rng.unit() < 0.5 { -1.0 } else { 1.0 };
            (
                side * rng.range(0.9, 2.0) * width,
                rng.range(0.01, 0.04),
                rng.range(-0.01, 0.01),
            )
        };
        let mut knots = Vec::new();
        if rng.unit() < 0.3 {
            knots.push(Knot {
                along: rng.range(0.12, 0.88) * length,
                across: rng.range(-0.28, 0.28) * width,
                radius: rng.range(0.006, 0.013),
            });
        }
        Self {
            seed: rng.seed(),
            tint,
            pith_across,
            pith_depth,
            taper,
            ring_spacing: rng.range(0.0045, 0.0085),
            ring_contrast: rng.range(0.55, 0.9),
            knots,
        }
    }

    /// The wood colour (sRGB-encoded, 0..1) at `along`/`across` tile units within the plank.
    fn grain(&self, along: f64, across: f64, length: f64, texel: f64) -> [f64; 3] {
        let s = self.seed;
        // The grain meanders a little across the board over its length.
        let t = across + 0.006 * fbm_local(along * 2.5, 0.0, 2, s ^ 0x11);
        // The log is neither straight nor round: the depth of the cut and the pith's position
        // wander along the board, which makes the arches irregular in size and spacing.
        let depth = self.pith_depth
            + self.taper * (along - 0.5 * length)
            + 0.009 * fbm_local(along * 2.2, 0.5, 3, s ^ 0x88);
        let pith = self.pith_across + 0.012 * noise(along * 1.3, 7.5, s ^ 0x99);
        let mut dist = ((t - pith).powi(2) + depth * depth).sqrt().max(1e-9);
        // The gradient of `dist` (along, across), for anti-aliasing the ring edges below; the
        // noise terms vary slowly and are left out.
        let mut grad = [depth * self.taper / dist, (t - pith) / dist];
        // Knots bulge the rings so that they flow around the branch.
        let mut knot_core: f64 = 0.0;
        let mut knot_rim: f64 = 0.0;
        for k in &self.knots {
            let (sx, sy) = (k.radius * 1.6, k.radius);
            let dx = (along - k.along) / sx;
            let dy = (across - k.across) / sy;
            let q = dx * dx + dy * dy;
            let bump = k.radius * 2.2 * (-q / 5.0).exp();
            dist += bump;
            grad[0] -= bump * 0.4 * dx / sx;
            grad[1] -= bump * 0.4 * dy / sy;
            // A slightly irregular outline: real knots are not perfect ellipses.
            let e = q.sqrt() * (1.0 + 0.12 * noise(dx * 1.5, dy * 1.5, s ^ 0xAA));
            knot_core = knot_core.max(smoothstep(1.0, 0.55, e));
            knot_rim = knot_rim.max((-((e - 1.0) / 0.18).powi(2)).exp());
        }
        // Rings wander with anisotropic warp noise, and their spacing varies year to year.
        let warp = fbm_local(along * 4.0, across * 16.0, 3, s ^ 0x22);
        let phase = dist / self.ring_spacing
            + 1.2 * fbm_local(dist / self.ring_spacing * 0.25, 0.5, 2, s ^ 0x33)
            + 0.55 * warp;
        let f = phase.rem_euclid(1.0);
        // Earlywood brightens slowly into dense latewood, which ends sharply at the next year.
        // The sharp edge is widened to about a texel and a half where the rings are dense
        // (the ring-width noise adds up to a third to the gradient), so that it does not alias.
        let cycles_per_texel = 1.3 * texel * grad[0].hypot(grad[1]) / self.ring_spacing;
        let edge = (1.5 * cycles_per_texel).clamp(0.05, 0.5);
        let late = smoothstep(0.5, 1.0 - edge, f) * smoothstep(1.0, 1.0 - edge, f);
        let year_strength = 0.75 + 0.25 * noise(phase.floor() * 0.37, 3.5, s ^ 0x44);
        let ring = late * self.ring_contrast * year_strength;

        let early_col = [0.75, 0.565, 0.37];
        let late_col = [0.45, 0.285, 0.155];
        let mut c = lerp3(early_col, late_col, ring);

        // Fibres: fine dark streaks stretched along the grain, and scattered pores.
        let fibre = fbm_local(along * 8.0, across * 260.0, 2, s ^ 0x55);
        let pores =
            smoothstep(0.6, 0.95, noise(along * 40.0, across * 520.0, s ^ 0x66)) * (1.0 - late);
        // Broad mottling: boards are never evenly coloured.
        let mottle = fbm_local(along * 3.0, across * 9.0, 3, s ^ 0x77);
        let shade =
            (1.0 + (0.05 + 0.1 * late) * fibre) * (1.0 - 0.14 * pores) * (1.0 + 0.09 * mottle);
        c = scale3(c, shade);

        // The knot: a dark, reddish core with a darker rim.
        let knot_col = [0.30, 0.16, 0.07];
        c = lerp3(c, knot_col, knot_core * 0.85);
        c = lerp3(c, [0.22, 0.11, 0.05], knot_rim * 0.5);
        [
            c[0] * self.tint[0],
            c[1] * self.tint[1],
            c[2] * self.tint[2],
        ]
    }
}

impl Layout {
    fn new() -> Self {
        let mut rng = Rng::new(SEED);
        let mut rows: Vec<Row> = Vec::with_capacity(ROWS);
        for r in 0..ROWS {
            let joints = Self::pick_joints(&mut rng, r, &rows);
            let planks = (0..joints.len())
                .map(|i| {
                    let next = joints.get(i + 1).copied().unwrap_or(joints[0] + 1.0);
                    Plank::new(&mut rng, next - joints[i])
                })
                .collect();
            rows.push(Row { joints, planks });
        }
        Self { rows }
    }

    /// Joints for row `r`, staggered against the rows already placed.
    ///
    /// Joints keep well clear of those in the neighbouring rows and a little clear of those
    /// two rows away, as floor layers do; the rows wrap, so the last rows also neighbour the
    /// first ones. After many failed tries the last candidate is taken as it is.
    fn pick_joints(rng: &mut Rng, r: usize, rows: &[Row]) -> Vec<f64> {
        let two = rng.unit() < 0.75;
        let clear_of = |joints: &[f64], other: usize, min: f64| {
            // Rows not placed yet impose nothing.
            rows.get(other % ROWS).is_none_or(|n| {
                joints
                    .iter()
                    .all(|&a| n.joints.iter().all(|&b| wrap_dist(a, b) > min))
            })
        };
        let mut joints = Vec::new();
        for _ in 0..200 {
            let start = rng.unit();
            joints = vec![start];
            if two {
                joints.push(start + rng.range(0.36, 0.64));
            }
            let ok = [(1, 0.15), (2, 0.07)].iter().all(|&(k, min)| {
                clear_of(&joints, r + ROWS - k, min) && clear_of(&joints, r + k, min)
            });
            if ok {
                break;
            }
        }
        joints
    }

    /// The texel colour at tile position `x`, `y` (0..1), `texel` being one texel's size.
    fn shade(&self, x: f64, y: f64, texel: f64) -> [f64; 3] {
        let rows_f = ROWS as f64;
        let r = ((y * rows_f).floor() as usize).min(ROWS - 1);
        let a = y * rows_f - r as f64;
        let row = &self.rows[r];
        let start = row.joints[0];
        let xs = if x < start { x + 1.0 } else { x };
        let i = row.joints.iter().rposition(|&j| j <= xs).unwrap_or(0);
        let next = row.joints.get(i + 1).copied().unwrap_or(start + 1.0);
        let along = xs - row.joints[i];
        let length = next - row.joints[i];
        let across = (a - 0.5) / rows_f;

        let mut c = row.planks[i].grain(along, across, length, texel);

        // Floor-wide wear and grime: periodic over the tile so that the repeat is seamless.
        let wear = fbm(x * 4.0, y * 4.0, 4, [4, 4], 0xBEEF);
        c = scale3(c, 1.0 + 0.05 * wear);

        // Seams: a dark gap with slightly darkened, rounded edges. Distances are measured in
        // texels of the 1024 texture so that the floor looks the same at other resolutions.
        let side = (0.5 - (a - 0.5).abs()) / rows_f;
        let end = along.min(length - along);
        let d = side.min(end) * f64::from(WOOD_SIZE);
        let bevel = 1.0 - 0.3 * (-d / 2.5).exp();
        c = scale3(c, bevel);
        let gap_half = 1.3;
        let open = smoothstep(gap_half - 0.8, gap_half + 0.8, d);
        let seam_col = [0.10, 0.06, 0.035];
        lerp3(seam_col, c, open)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn size_is_as_asked() {
        for size in [0, 1, 17, 64] {
            let img = generate_wood(size);
            assert_eq!(img.dimensions(), (size, size));
        }
    }

    #[test]
    fn opaque() {
        let img = generate_wood(64);
        assert!(img.pixels().all(|p| p.0[3] == 255));
    }

    #[test]
    fn deterministic() {
        let a = generate_wood(128);
        let b = generate_wood(128);
        assert_eq!(a.as_raw(), b.as_raw());
    }

    /// Mean absolute difference between columns `c0` and `c1`, over all rows and RGB.
    fn column_diff(img: &RgbaImage, c0: u32, c1: u32) -> f64 {
        let mut sum = 0.0;
        for y in 0..img.height() {
            let p = img.get_pixel(c0, y).0;
            let q = img.get_pixel(c1, y).0;
            for k in 0..3 {
                sum += (f64::from(p[k]) - f64::from(q[k])).abs();
            }
        }
        sum / f64::from(img.height() * 3)
    }

    fn interior_mean(img: &RgbaImage, diff: impl Fn(&RgbaImage, u32, u32) -> f64) -> f64 {
        let n = img.width();
        let samples: Vec<f64> = (1..n - 2).map(|c| diff(img, c, c + 1)).collect();
        samples.iter().sum::<f64>() / samples.len() as f64
    }

    #[test]
    fn tiles_seamlessly_both_ways() {
        let img = generate_wood(256);
        let n = img.width();
        let across_x = column_diff(&img, n - 1, 0);
        let inside_x = interior_mean(&img, column_diff);
        assert!(
            across_x < 1.5 * inside_x + 1.0,
            "x wrap: {across_x} vs interior {inside_x}"
        );
        // The same for rows: transposing the image turns rows into columns.
        let t = RgbaImage::from_fn(n, n, |x, y| *img.get_pixel(y, x));
        let across_y = column_diff(&t, n - 1, 0);
        let inside_y = interior_mean(&t, column_diff);
        assert!(
            across_y < 1.5 * inside_y + 1.0,
            "y wrap: {across_y} vs interior {inside_y}"
        );
    }

    #[test]
    fn looks_like_wood_not_a_flat_colour() {
        // The tiling and determinism checks above pass for a constant image too: hold the
        // picture to what makes it wood: a warm brown, light and dark grain, detail everywhere.
        let img = generate_wood(256);
        let count = f64::from(img.width() * img.height());
        let mut sum = [0.0_f64; 3];
        let mut luma = Vec::with_capacity(count as usize);
        for p in img.pixels() {
            let [r, g, b, _] = p.0.map(f64::from);
            sum[0] += r;
            sum[1] += g;
            sum[2] += b;
            luma.push(0.2126 * r + 0.7152 * g + 0.0722 * b);
        }
        let [r, g, b] = sum.map(|s| s / count);
        let mean = luma.iter().sum::<f64>() / count;
        let spread = (luma.iter().map(|l| (l - mean).powi(2)).sum::<f64>() / count).sqrt();
        let detail = interior_mean(&img, column_diff);
        eprintln!("mean rgb ({r:.1}, {g:.1}, {b:.1}), luma spread {spread:.2}, detail {detail:.2}");
        assert!(r > g && g > b && r > 1.3 * b, "not brown: ({r}, {g}, {b})");
        assert!((40.0..200.0).contains(&mean), "mean luma {mean}");
        assert!(spread > 8.0, "luma spread {spread}: no grain");
        assert!(detail > 1.0, "neighbouring columns differ by {detail} only");
    }

    #[test]
    fn the_shipped_texture_is_what_the_generator_draws() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/wood.png");
        let shipped = image::open(&path).expect("assets/wood.png").into_rgba8();
        let drawn = generate_wood(WOOD_SIZE);
        assert_eq!(shipped.dimensions(), drawn.dimensions());
        let differing = shipped
            .pixels()
            .zip(drawn.pixels())
            .filter(|(a, b)| a != b)
            .count();
        assert_eq!(
            differing, 0,
            "assets/wood.png differs from the generator's output"
        );
    }
}
