//! Uniform points on a triangle: barycentrics from the square by the low-distortion map of
//! Heitz (2019), and the same map onto a triangle in space.

use mc_core::{Float, Sampler, Vector3, kernels};

use crate::clamp_uniform;
use crate::error::WarpError;

/// Barycentrics of the low-distortion map, with b₂ taken from the uniform it equals.
///
/// Case u₀ < u₁: (b₀, b₁) = (u₀/2, u₁ − u₀/2), so b₀ + b₁ = u₁ and b₂ = 1 − u₁ (exact for
/// u₁ ≥ ½, and never the sum of two rounded barycentrics). Otherwise the roles swap. Which case
/// holds is as random as u, so it is chosen arithmetically ([`kernels::blend`] of finite
/// values, bit for bit the two branches), not by a branch the CPU would mispredict.
#[inline]
fn heitz_sample<F: Float>(u: [F; 2]) -> [F; 3] {
    // 1 when u₀ < u₁ (u₀ − u₁ < 0); u₀ = u₁ gives +0, the second case.
    let first = kernels::sign_bit_as_unit(u[0] - u[1]);
    let half_smaller = F::HALF * kernels::blend(first, u[0], u[1]);
    [
        kernels::blend(first, half_smaller, u[0] - half_smaller),
        kernels::blend(first, u[1] - half_smaller, half_smaller),
        F::ONE - kernels::blend(first, u[1], u[0]),
    ]
}

/// The inverse of [`heitz_sample`]: b₁ > b₀ came from u₀ < u₁.
#[inline]
fn heitz_invert<F: Float>(b: [F; 3]) -> [F; 2] {
    let (u0, u1) = if b[1] > b[0] {
        (F::TWO * b[0], b[0] + b[1])
    } else {
        (b[0] + b[1], F::TWO * b[1])
    };
    [clamp_uniform(u0), clamp_uniform(u1)]
}

/// Tolerance of the barycentric membership test: a few ulps of 1, the rounding of `sample`.
#[inline]
fn barycentric_tolerance<F: Float>() -> F {
    F::from_f64(4.0) * F::epsilon()
}

/// |v| through v scaled by its largest coordinate, so that neither the squares of a needle's
/// tiny normal (1e-20 squared is below f32's range) nor those of huge coordinates leave `F`.
#[inline]
fn scaled_length<F: Float>(v: F::Vec3) -> F {
    let m = v.x().abs().max(v.y().abs()).max(v.z().abs());
    if m == F::ZERO {
        return F::ZERO;
    }
    F::Vec3::new(v.x() / m, v.y() / m, v.z() / m).length() * m
}

#[inline]
fn inside_reference<F: Float>(b: [F; 3]) -> bool {
    let tol = barycentric_tolerance::<F>();
    b[0] >= -tol
        && b[1] >= -tol
        && b[2] >= -tol
        && (b[0] + b[1] + b[2] - F::ONE).abs() <= F::TWO * tol
}

/// Uniform barycentrics (b₀, b₁, b₂) on a triangle, by the low-distortion square ↔ triangle map
/// of Heitz, "A Low-Distortion Map Between Triangle and Square" (2019), the map pbrt-v4's
/// `SampleUniformTriangle` uses.
///
/// u₀ < u₁: (b₀, b₁) = (u₀/2, u₁ − u₀/2); otherwise (b₀, b₁) = (u₀ − u₁/2, u₁/2); b₂ = 1 − b₀ − b₁.
///
/// The square is cut along its diagonal and each half sheared onto the triangle, so the map is
/// continuous, area-preserving up to the constant 1/2 and far less distorted than the classic
/// √u₀ fold. b₂ is computed as 1 − u₁ (resp. 1 − u₀), which is what b₀ + b₁ equals exactly,
/// so the three barycentrics are all ≥ 0 and sum to 1 within one rounding.
///
/// **Point**: the barycentrics `[b₀, b₁, b₂]`; the point of a triangle (p₀, p₁, p₂) is
/// b₀p₀ + b₁p₁ + b₂p₂ (see [`TriangleSurface`] for that form). **Density** 2 with respect to
/// **area** in the (b₀, b₁) plane (the reference triangle has area ½), 0 outside it
/// (membership within 4ε). **Inverse**: b₁ > b₀ ↦ (2b₀, b₀ + b₁), otherwise (b₀ + b₁, 2b₁); within
/// 2ε of the input (one rounding in each of sample and invert).
///
/// ```
/// use mc_hemisphere::{Sampler, UniformTriangle};
///
/// let b = UniformTriangle.sample([0.25f64, 0.75]);
/// assert_eq!(b, [0.125, 0.625, 0.25]);
/// assert_eq!(UniformTriangle.pdf(b), 2.0);
/// assert_eq!(UniformTriangle.invert(b), [0.25, 0.75]);
/// assert_eq!(UniformTriangle.pdf([0.7f32, 0.7, -0.4]), 0.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UniformTriangle;

impl<F: Float> Sampler<F> for UniformTriangle {
    type Uniform = [F; 2];
    type Point = [F; 3];

    #[inline]
    fn sample(&self, u: [F; 2]) -> [F; 3] {
        mc_core::debug_assert_canonical!(u);
        heitz_sample(u)
    }

    #[inline]
    fn pdf(&self, b: [F; 3]) -> F {
        if inside_reference(b) { F::TWO } else { F::ZERO }
    }

    #[inline]
    fn invert(&self, b: [F; 3]) -> [F; 2] {
        heitz_invert(b)
    }

    #[inline]
    fn sample_with_pdf(&self, u: [F; 2]) -> ([F; 3], F) {
        mc_core::debug_assert_canonical!(u);
        (heitz_sample(u), F::TWO)
    }
}

mc_core::sampler_methods! {
    impl[] Sampler<any F> for UniformTriangle {
        uniform: [F; 2],
        point: [F; 3],
        measure: "area in the (b₀, b₁) plane",
    }
}

/// Uniform points on a triangle (p₀, p₁, p₂) in space: the barycentrics of [`UniformTriangle`]
/// applied to the vertices, x = b₀p₀ + b₁p₁ + b₂p₂.
///
/// **Density** 1/area, area = |(p₁ − p₀) × (p₂ − p₀)|/2, with respect to **area** on the
/// triangle, 0 off it (a point within a relative 16ε of the plane and of the edges is on it).
/// **Inverse**: the barycentrics of x by the ratios of sub-triangle areas (Cramer's rule on
/// the two edge vectors), then the inverse of [`UniformTriangle`]; within about 8ε·(longest
/// edge)/(shortest altitude) of the input.
///
/// Convert to solid angle at a shading point with
/// [`area_to_solid_angle_pdf`](crate::area_to_solid_angle_pdf).
///
/// ```
/// use mc_hemisphere::{Sampler, TriangleSurface};
/// use mc_core::glam::DVec3;
///
/// let tri = TriangleSurface::<f64>::new(DVec3::ZERO, DVec3::new(2.0, 0.0, 0.0), DVec3::new(0.0, 2.0, 5.0))?;
/// let x = tri.sample([0.3, 0.6]);
/// assert!((tri.pdf(x) - 1.0 / tri.area()).abs() <= 1e-15);
/// let u = tri.invert(x);
/// assert!((u[0] - 0.3).abs() <= 1e-14 && (u[1] - 0.6).abs() <= 1e-14);
/// assert!(TriangleSurface::<f64>::new(DVec3::ZERO, DVec3::X, DVec3::X * 2.0).is_err());
/// # Ok::<(), mc_hemisphere::WarpError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriangleSurface<F: Float> {
    vertices: [F::Vec3; 3],
    /// (p₁ − p₀) × (p₂ − p₀) divided by its length.
    unit_normal: F::Vec3,
    /// |(p₁ − p₀) × (p₂ − p₀)|, twice the area.
    twice_area: F,
    area: F,
    density: F,
}

impl<F: Float> TriangleSurface<F> {
    /// The triangle with vertices p₀, p₁, p₂ (any orientation).
    ///
    /// # Errors
    /// [`WarpError::NonFiniteVector`] for a NaN or infinite coordinate (index of the vertex);
    /// [`WarpError::DegenerateTriangle`] when the vertices are collinear in `F` (zero area) or
    /// the area is so small or large that it or 1/area is not a finite positive number (the
    /// cross product of the edges must be finite: coordinates up to about 10¹⁹ in f32). The
    /// normal's length is taken in a scaled form, so a needle whose squared normal length
    /// underflows (1 × 10⁻²⁰ in f32) is still measured exactly.
    pub fn new(p0: F::Vec3, p1: F::Vec3, p2: F::Vec3) -> Result<Self, WarpError> {
        let vertices = [p0, p1, p2];
        for (index, v) in vertices.iter().enumerate() {
            if !(v.x().is_finite() && v.y().is_finite() && v.z().is_finite()) {
                return Err(WarpError::NonFiniteVector {
                    index,
                    vector: v.to_array().map(Float::into_f64),
                });
            }
        }
        let scaled_normal = (p1 - p0).cross(p2 - p0);
        let twice_area = scaled_length::<F>(scaled_normal);
        let area = F::HALF * twice_area;
        let density = F::ONE / area;
        if !(area > F::ZERO && area.is_finite() && density.is_finite()) {
            return Err(WarpError::DegenerateTriangle {
                measure: area.into_f64(),
            });
        }
        Ok(Self {
            vertices,
            unit_normal: scaled_normal * (F::ONE / twice_area),
            twice_area,
            area,
            density,
        })
    }

    /// The vertices (p₀, p₁, p₂).
    #[inline]
    pub fn vertices(&self) -> [F::Vec3; 3] {
        self.vertices
    }

    /// The area |(p₁ − p₀) × (p₂ − p₀)|/2.
    #[inline]
    pub fn area(&self) -> F {
        self.area
    }

    /// The unit normal (p₁ − p₀) × (p₂ − p₀)/|…| (right-handed in the vertex order).
    #[inline]
    pub fn normal(&self) -> F::Vec3 {
        self.unit_normal
    }

    /// The barycentrics (b₀, b₁, b₂) of a point, from the areas of the sub-triangles it forms
    /// with the edges (projected on the normal, so a point off the plane gets those of its
    /// projection): ((x − p₀) × (p₂ − p₀))·n̂ / |(p₁ − p₀) × (p₂ − p₀)| and its like, with the
    /// unit normal n̂, so nothing is squared.
    #[inline]
    pub fn barycentrics(&self, x: F::Vec3) -> [F; 3] {
        let [p0, p1, p2] = self.vertices;
        let n = self.unit_normal;
        let inv = F::ONE / self.twice_area;
        let b1 = (x - p0).cross(p2 - p0).dot(n) * inv;
        let b2 = (p1 - p0).cross(x - p0).dot(n) * inv;
        // b₀ from its own sub-triangle rather than 1 − b₁ − b₂, precise near p₀'s opposite edge.
        let b0 = (p1 - x).cross(p2 - x).dot(n) * inv;
        [b0, b1, b2]
    }

    #[inline]
    fn point(&self, b: [F; 3]) -> F::Vec3 {
        let [p0, p1, p2] = self.vertices;
        p0 * b[0] + p1 * b[1] + p2 * b[2]
    }

    #[inline]
    fn on_plane(&self, x: F::Vec3) -> bool {
        let [p0, p1, p2] = self.vertices;
        let scale = scaled_length::<F>(p1 - p0)
            .max(scaled_length::<F>(p2 - p0))
            .max(scaled_length::<F>(x - p0));
        let off = (x - p0).dot(self.unit_normal);
        off.abs() <= F::from_f64(16.0) * F::epsilon() * scale
    }
}

impl<F: Float> Sampler<F> for TriangleSurface<F> {
    type Uniform = [F; 2];
    type Point = F::Vec3;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec3 {
        mc_core::debug_assert_canonical!(u);
        self.point(heitz_sample(u))
    }

    #[inline]
    fn pdf(&self, x: F::Vec3) -> F {
        let b = self.barycentrics(x);
        let tol = F::from_f64(16.0) * F::epsilon();
        if b[0] >= -tol && b[1] >= -tol && b[2] >= -tol && self.on_plane(x) {
            self.density
        } else {
            F::ZERO
        }
    }

    #[inline]
    fn invert(&self, x: F::Vec3) -> [F; 2] {
        heitz_invert(self.barycentrics(x))
    }

    #[inline]
    fn sample_with_pdf(&self, u: [F; 2]) -> (F::Vec3, F) {
        mc_core::debug_assert_canonical!(u);
        (self.sample(u), self.density)
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for TriangleSurface<F> {
        uniform: [F; 2],
        point: F::Vec3,
        measure: "area",
    }
}
