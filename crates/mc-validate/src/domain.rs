//! Where a χ² test bins its samples: the domains and their cells, with each cell's
//! probability under a pdf by adaptive quadrature.

use crate::erased::{ErasedSampler, Point};
use crate::stats::quad::simpson_2d;
use mc_core::Float;

/// How a sample space is cut into cells for χ²: an interval, a rectangle, the unit disk, or the
/// sphere in bands of cos θ (which also gives the hemisphere and the cone).
#[derive(Clone, Debug)]
pub enum Domain {
    /// Directions, binned in (φ ∈ [0, 2π), z = cos θ) with the given z edges (from −1 to 1);
    /// equal-area, so the cell's probability is ∫∫ pdf dφ dz.
    Sphere {
        /// Band edges in z, increasing, from −1 to 1.
        z_edges: Vec<f64>,
        /// Number of φ slices.
        phi_bins: usize,
    },
    /// The unit disk in (r² ∈ [0, 1], φ): dA = ½ d(r²) dφ.
    Disk {
        /// Bins in r².
        r2_bins: usize,
        /// Bins in φ.
        phi_bins: usize,
    },
    /// An interval of the line, in equal bins.
    Line {
        /// The interval.
        range: (f64, f64),
        /// Number of bins.
        bins: usize,
    },
    /// A rectangle in (x, y).
    Rect {
        /// x range.
        x: (f64, f64),
        /// y range.
        y: (f64, f64),
        /// Bins in x.
        nx: usize,
        /// Bins in y.
        ny: usize,
    },
}

impl Domain {
    /// `bins` equal bins over `[lo, hi]`.
    pub fn line(lo: f64, hi: f64, bins: usize) -> Self {
        Domain::Line {
            range: (lo, hi),
            bins,
        }
    }

    /// `nx × ny` equal cells over `[x0, x1] × [y0, y1]`.
    pub fn rectangle(x: (f64, f64), y: (f64, f64), nx: usize, ny: usize) -> Self {
        Domain::Rect { x, y, nx, ny }
    }

    /// The unit disk in `r2_bins` rings of equal area times `phi_bins` sectors.
    pub fn disk(r2_bins: usize, phi_bins: usize) -> Self {
        Domain::Disk { r2_bins, phi_bins }
    }

    /// `bands` equal bands of z over [0, 1], plus the lower hemisphere as one band of its own.
    pub fn hemisphere(bands: usize, phi_bins: usize) -> Self {
        let mut z_edges = vec![-1.0];
        z_edges.extend((0..=bands).map(|i| i as f64 / bands as f64));
        Domain::Sphere { z_edges, phi_bins }
    }

    /// `bands` equal bands of z over [−1, 1].
    pub fn sphere(bands: usize, phi_bins: usize) -> Self {
        let z_edges = (0..=bands)
            .map(|i| -1.0 + 2.0 * i as f64 / bands as f64)
            .collect();
        Domain::Sphere { z_edges, phi_bins }
    }

    /// `bands` equal bands of z over [cos_max, 1], and [−1, cos_max] as one band.
    pub fn cone(cos_max: f64, bands: usize, phi_bins: usize) -> Self {
        let mut z_edges = vec![-1.0];
        z_edges.extend((0..=bands).map(|i| cos_max + (1.0 - cos_max) * i as f64 / bands as f64));
        z_edges.dedup();
        Domain::Sphere { z_edges, phi_bins }
    }

    fn dims(&self) -> (usize, usize) {
        match self {
            Domain::Sphere { z_edges, phi_bins } => (*phi_bins, z_edges.len() - 1),
            Domain::Disk { r2_bins, phi_bins } => (*r2_bins, *phi_bins),
            Domain::Rect { nx, ny, .. } => (*nx, *ny),
            Domain::Line { bins, .. } => (*bins, 1),
        }
    }

    /// Number of cells, the last one being "outside the domain".
    pub fn cells(&self) -> usize {
        let (a, b) = self.dims();
        a * b + 1
    }

    pub(crate) fn short(&self) -> String {
        let (a, b) = self.dims();
        match self {
            Domain::Sphere { .. } => format!("χ² (φ,cosθ) {a}×{b}"),
            Domain::Disk { .. } => format!("χ² (r²,φ) {a}×{b}"),
            Domain::Rect { .. } => format!("χ² (x,y) {a}×{b}"),
            Domain::Line { .. } => format!("χ² x {a}"),
        }
    }

    /// The cell of a sample (the last cell for anything outside the domain).
    pub fn cell_of<F: Float>(&self, p: &Point<F>) -> usize {
        let outside = self.cells() - 1;
        let bin = |v: f64, lo: f64, hi: f64, n: usize| -> Option<usize> {
            if !(lo..=hi).contains(&v) {
                return None;
            }
            Some((((v - lo) / (hi - lo) * n as f64) as usize).min(n - 1))
        };
        let phi_of = |x: f64, y: f64| {
            let phi = y.atan2(x);
            if phi < 0.0 {
                phi + 2.0 * std::f64::consts::PI
            } else {
                phi
            }
        };
        match (self, p) {
            (Domain::Sphere { z_edges, phi_bins }, Point::Direction(x, y, z)) => {
                let (x, y, z) = (x.into_f64(), y.into_f64(), z.into_f64());
                let len = (x * x + y * y + z * z).sqrt();
                if (len - 1.0).abs() > 1e-3 || !len.is_finite() {
                    return outside;
                }
                let Some(i) = bin(phi_of(x, y), 0.0, 2.0 * std::f64::consts::PI, *phi_bins) else {
                    return outside;
                };
                // Near the pole z itself is coarse in f32 (a 1e-5 cap spans ~170 values of z):
                // bin by 1 − z = (x² + y²)/(1 + z), which keeps the precision of x and y.
                let z = if z > 0.5 {
                    1.0 - (x * x + y * y) / (1.0 + z)
                } else {
                    z
                };
                let bands = z_edges.len() - 1;
                let j = z_edges[1..].partition_point(|&e| e <= z).min(bands - 1);
                j * phi_bins + i
            }
            (Domain::Disk { r2_bins, phi_bins }, Point::Planar(x, y)) => {
                let (x, y) = (x.into_f64(), y.into_f64());
                // The closed disk, with the rounding of a few ulps of F that every disk warp
                // documents (mc-hemisphere's pdf accepts r² ≤ 1 + 4ε) folded into the last ring.
                let r2 = x * x + y * y;
                let r2 = if r2 > 1.0 && r2 <= 1.0 + 8.0 * epsilon_of::<F>() {
                    1.0
                } else {
                    r2
                };
                let Some(i) = bin(r2, 0.0, 1.0, *r2_bins) else {
                    return outside;
                };
                let Some(j) = bin(phi_of(x, y), 0.0, 2.0 * std::f64::consts::PI, *phi_bins) else {
                    return outside;
                };
                j * r2_bins + i
            }
            (
                Domain::Rect {
                    x: xr,
                    y: yr,
                    nx,
                    ny,
                },
                Point::Planar(x, y),
            ) => {
                let Some(i) = bin(x.into_f64(), xr.0, xr.1, *nx) else {
                    return outside;
                };
                let Some(j) = bin(y.into_f64(), yr.0, yr.1, *ny) else {
                    return outside;
                };
                j * nx + i
            }
            (Domain::Line { range, bins }, Point::Scalar(x)) => {
                bin(x.into_f64(), range.0, range.1, *bins).unwrap_or(outside)
            }
            _ => outside,
        }
    }

    /// Each cell's probability under `pdf`, by adaptive quadrature in the cell's coordinates.
    pub fn cell_probabilities<F: Float>(&self, sampler: &dyn ErasedSampler<F>) -> Vec<f64> {
        let rel_tol = (epsilon_of::<F>() * 64.0).max(1e-9);
        let depth = 22;
        let mut out = vec![0.0; self.cells()];
        let two_pi = 2.0 * std::f64::consts::PI;
        match self {
            Domain::Sphere { z_edges, phi_bins } => {
                for j in 0..z_edges.len() - 1 {
                    for i in 0..*phi_bins {
                        let phi = (
                            two_pi * i as f64 / *phi_bins as f64,
                            two_pi * (i + 1) as f64 / *phi_bins as f64,
                        );
                        let mut f = |phi: f64, z: f64| {
                            let s = ((1.0 - z) * (1.0 + z)).max(0.0).sqrt();
                            let p = Point::Direction(
                                F::from_f64(s * phi.cos()),
                                F::from_f64(s * phi.sin()),
                                F::from_f64(z),
                            );
                            sampler.pdf(p).into_f64()
                        };
                        out[j * phi_bins + i] =
                            interior_2d(&mut f, phi, (z_edges[j], z_edges[j + 1]), rel_tol, depth);
                    }
                }
            }
            Domain::Disk { r2_bins, phi_bins } => {
                for j in 0..*phi_bins {
                    for i in 0..*r2_bins {
                        let r2 = (i as f64 / *r2_bins as f64, (i + 1) as f64 / *r2_bins as f64);
                        let phi = (
                            two_pi * j as f64 / *phi_bins as f64,
                            two_pi * (j + 1) as f64 / *phi_bins as f64,
                        );
                        let mut f = |s: f64, phi: f64| {
                            let r = s.max(0.0).sqrt();
                            let p = Point::Planar(
                                F::from_f64(r * phi.cos()),
                                F::from_f64(r * phi.sin()),
                            );
                            0.5 * sampler.pdf(p).into_f64()
                        };
                        out[j * r2_bins + i] = interior_2d(&mut f, r2, phi, rel_tol, depth);
                    }
                }
            }
            Domain::Line { range, bins } => {
                for (i, cell) in out.iter_mut().take(*bins).enumerate() {
                    let width = (range.1 - range.0) / *bins as f64;
                    let (a, b) = (range.0 + width * i as f64, range.0 + width * (i + 1) as f64);
                    let (e, scale) = ((b - a) * 1e-9, 1.0 / (1.0 - 2e-9));
                    let mut f = |x: f64| sampler.pdf(Point::Scalar(F::from_f64(x))).into_f64();
                    *cell =
                        scale * crate::stats::quad::simpson(&mut f, a + e, b - e, rel_tol, depth);
                }
            }
            Domain::Rect { x, y, nx, ny } => {
                for j in 0..*ny {
                    for i in 0..*nx {
                        let xs = (
                            x.0 + (x.1 - x.0) * i as f64 / *nx as f64,
                            x.0 + (x.1 - x.0) * (i + 1) as f64 / *nx as f64,
                        );
                        let ys = (
                            y.0 + (y.1 - y.0) * j as f64 / *ny as f64,
                            y.0 + (y.1 - y.0) * (j + 1) as f64 / *ny as f64,
                        );
                        let mut f = |a: f64, b: f64| {
                            sampler
                                .pdf(Point::Planar(F::from_f64(a), F::from_f64(b)))
                                .into_f64()
                        };
                        out[j * nx + i] = interior_2d(&mut f, xs, ys, rel_tol, depth);
                    }
                }
            }
        }
        out
    }
}

/// ∫∫ over a cell, evaluating the pdf strictly inside it (the rectangle shrunk by 1e-9 of
/// its width on each side, the result rescaled): a support's edge often lies on a cell's edge
/// (a cone's cap, a table's cell), and a nonzero value there would leak into its zero neighbour.
fn interior_2d(
    f: &mut dyn FnMut(f64, f64) -> f64,
    x: (f64, f64),
    y: (f64, f64),
    rel_tol: f64,
    depth: u32,
) -> f64 {
    let shrink = |a: (f64, f64)| {
        let e = (a.1 - a.0) * 1e-9;
        (a.0 + e, a.1 - e)
    };
    let (xi, yi) = (shrink(x), shrink(y));
    let scale = (x.1 - x.0) * (y.1 - y.0) / ((xi.1 - xi.0) * (yi.1 - yi.0));
    scale * simpson_2d(f, xi, yi, rel_tol, depth)
}

/// Machine epsilon of `F`, as f64.
pub fn epsilon_of<F: Float>() -> f64 {
    2f64.powi(1 - F::MANTISSA_DIGITS as i32)
}
