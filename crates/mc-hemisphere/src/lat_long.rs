//! The latitude–longitude (equirectangular) map between the square and the sphere, and its
//! Jacobian.

use mc_core::{Float, Sampler, Vector3, kernels};

use crate::clamp_uniform;
use crate::frame::Frame;
use crate::spherical::phi_xy;

/// 2π²: dω = sin θ dθ dφ = 2π² sin θ du dv for (φ, θ) = (2πu, πv).
#[inline]
fn two_pi_squared<F: Float>() -> F {
    F::from_f64(19.739_208_802_178_716)
}

/// √(x² + y²) scaled by max(|x|, |y|), so that sin θ down to the smallest subnormal does not
/// underflow to 0 (f32 squares vanish below 10⁻²³).
#[inline]
fn hypot<F: Float>(x: F, y: F) -> F {
    let m = x.abs().max(y.abs());
    if m == F::ZERO {
        return F::ZERO;
    }
    let (a, b) = (x / m, y / m);
    m * kernels::sqrt(a * a + b * b)
}

/// A density over the lat-long square (u, v) ∈ [0,1)², φ = 2πu, θ = πv, converted to a density
/// with respect to **solid angle**: p_ω = p_uv / (2π² sin θ), since dω = sin θ dθ dφ =
/// 2π² sin θ du dv. A zero density stays 0; a positive one at sin θ = 0 (a pole) is +∞, the
/// true limit.
///
/// This is the conversion an environment map sampled by a table over its pixels needs; the
/// table itself must be weighted by sin θ for the result to follow the radiance.
///
/// ```
/// use mc_hemisphere::uv_to_solid_angle_pdf;
/// use core::f64::consts::PI;
/// // Uniform (u, v) seen at the equator.
/// assert!((uv_to_solid_angle_pdf(1.0f64, 1.0) - 1.0 / (2.0 * PI * PI)).abs() <= 1e-17);
/// assert_eq!(uv_to_solid_angle_pdf(0.0f64, 0.0), 0.0);
/// ```
#[inline]
pub fn uv_to_solid_angle_pdf<F: Float>(pdf_uv: F, sin_theta: F) -> F {
    if pdf_uv == F::ZERO {
        F::ZERO
    } else {
        pdf_uv / (two_pi_squared::<F>() * sin_theta)
    }
}

/// The inverse of [`uv_to_solid_angle_pdf`]: p_uv = p_ω · 2π² sin θ.
///
/// ```
/// use mc_hemisphere::{solid_angle_to_uv_pdf, uv_to_solid_angle_pdf};
/// let p = uv_to_solid_angle_pdf(0.7f64, 0.3);
/// assert!((solid_angle_to_uv_pdf(p, 0.3) - 0.7).abs() <= 1e-15);
/// ```
#[inline]
pub fn solid_angle_to_uv_pdf<F: Float>(pdf_solid_angle: F, sin_theta: F) -> F {
    pdf_solid_angle * two_pi_squared::<F>() * sin_theta
}

/// The latitude–longitude (equirectangular) map around an up axis: (u, v) ∈ [0,1)² ↦ the
/// direction with φ = 2πu about the frame's normal (from its tangent toward its bitangent) and
/// θ = πv from the normal, i.e. `frame.to_world(sin θ cos φ, sin θ sin φ, cos θ)`.
///
/// (sin, cos) of θ and φ come from [`kernels::sin_cos_turns`] of v/2 and u, whose reduction is
/// exact in turns, so sin θ keeps its full relative precision at both poles (v → 0 and
/// v → 1) instead of the ulp of π that sin(πv) would lose; the same sin θ feeds the density.
///
/// **Density** of a uniform (u, v): 1/(2π² sin θ) with respect to **solid angle**; +∞ at the
/// two poles. It is +∞ in `F` wherever 1/(2π² sin θ) exceeds `F`'s range: at u₁ = 0 (the
/// only uniform that reaches the pole itself) and for u₁ below about 5·10⁻⁴¹ in f32
/// (sin θ = πu₁ < 1/(2π²·`F::MAX`); about 9·10⁻³¹¹ in f64, i.e. only subnormal u₁); near
/// u₁ → 1 it stays finite (1 − u₁ ≥ ε/2). [`Sampler::sample_with_pdf`] takes sin θ from u;
/// [`Sampler::pdf`] recomputes it from the direction in the frame, which agrees to a few ε
/// relative for the axis-aligned frames, but a frame off the axes rounds every direction by
/// about ε absolutely, which moves the recomputed 1/(2π² sin θ) by about ε/sin θ relative
/// and, for u₁ up to about ε/π, rounds the direction onto the pole, where `pdf` is +∞ while
/// `sample_with_pdf` is finite. **Inverse**: u = φ/(2π), v = atan2(sin θ, cos θ)/π in
/// the frame; within about 8ε of the input away from the poles and the seam u ≈ 0 (in f64; the
/// frame's rounding adds a few ε in f32).
///
/// Use [`LatLong::direction`], [`LatLong::uv`] and the free functions
/// [`uv_to_solid_angle_pdf`] / [`solid_angle_to_uv_pdf`] to sample an environment image by a
/// table over its pixels instead of uniformly.
///
/// ```
/// use mc_hemisphere::{LatLong, Sampler};
/// use mc_core::glam::DVec3;
/// use core::f64::consts::PI;
///
/// let map = LatLong::<f64>::z_up();
/// let w = map.sample([0.25, 0.5]);
/// assert!((w - DVec3::Y).length() <= 1e-16);
/// assert!((map.pdf(w) - 1.0 / (2.0 * PI * PI)).abs() <= 1e-17);
/// let u = map.invert(w);
/// assert!((u[0] - 0.25).abs() <= 1e-16 && (u[1] - 0.5).abs() <= 1e-16);
///
/// let y_up = LatLong::<f64>::from_up(DVec3::Y);
/// assert!((y_up.direction([0.7, 0.0]) - DVec3::Y).length() <= 1e-16);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LatLong<F: Float> {
    frame: Frame<F>,
}

impl<F: Float> LatLong<F> {
    /// The map whose pole θ = 0 is `frame.normal` and whose seam φ = 0 is `frame.tangent`.
    #[inline]
    pub fn new(frame: Frame<F>) -> Self {
        Self { frame }
    }

    /// The map with +z up and the seam on +x (the identity frame).
    #[inline]
    pub fn z_up() -> Self {
        Self::new(Frame {
            tangent: F::Vec3::new(F::ONE, F::ZERO, F::ZERO),
            bitangent: F::Vec3::new(F::ZERO, F::ONE, F::ZERO),
            normal: F::Vec3::new(F::ZERO, F::ZERO, F::ONE),
        })
    }

    /// The map around a unit `up` axis, with the frame of [`Frame::from_normal`].
    #[inline]
    pub fn from_up(up: F::Vec3) -> Self {
        Self::new(Frame::from_normal(up))
    }

    /// The frame (pole = normal, seam = tangent).
    #[inline]
    pub fn frame(&self) -> Frame<F> {
        self.frame
    }

    /// The direction of (u, v): φ = 2πu, θ = πv in the frame.
    #[inline]
    pub fn direction(&self, uv: [F; 2]) -> F::Vec3 {
        let (sin_theta, cos_theta) = kernels::sin_cos_turns(F::HALF * uv[1]);
        let (sin_phi, cos_phi) = kernels::sin_cos_turns(uv[0]);
        self.frame.to_world(F::Vec3::new(
            sin_theta * cos_phi,
            sin_theta * sin_phi,
            cos_theta,
        ))
    }

    /// sin θ = sin(πv) of a point of the square, precise at both poles.
    #[inline]
    pub fn sin_theta(&self, uv: [F; 2]) -> F {
        kernels::sin_cos_turns(F::HALF * uv[1]).0
    }

    /// The (u, v) of a unit direction, in `[0, 1)²`: u = φ/(2π), v = θ/π.
    #[inline]
    pub fn uv(&self, w: F::Vec3) -> [F; 2] {
        let local = self.frame.to_local(w);
        let (x, y, z) = (local.x(), local.y(), local.z());
        let theta = hypot(x, y).atan2(z);
        [
            clamp_uniform(phi_xy(x, y) * F::INV_TWO_PI),
            clamp_uniform(theta * F::INV_PI),
        ]
    }

    /// sin θ of a unit direction in this frame, √(x² + y²) of its local coordinates.
    #[inline]
    pub fn direction_sin_theta(&self, w: F::Vec3) -> F {
        let local = self.frame.to_local(w);
        let s = hypot(local.x(), local.y());
        if s > F::ONE { F::ONE } else { s }
    }
}

impl<F: Float> Sampler<F> for LatLong<F> {
    type Uniform = [F; 2];
    type Point = F::Vec3;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec3 {
        mc_core::debug_assert_canonical!(u);
        self.direction(u)
    }

    /// 1/(2π² sin θ) per unit solid angle, sin θ measured in the frame.
    #[inline]
    fn pdf(&self, w: F::Vec3) -> F {
        uv_to_solid_angle_pdf(F::ONE, self.direction_sin_theta(w))
    }

    #[inline]
    fn invert(&self, w: F::Vec3) -> [F; 2] {
        self.uv(w)
    }

    #[inline]
    fn sample_with_pdf(&self, u: [F; 2]) -> (F::Vec3, F) {
        mc_core::debug_assert_canonical!(u);
        (
            self.direction(u),
            uv_to_solid_angle_pdf(F::ONE, self.sin_theta(u)),
        )
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for LatLong<F> {
        uniform: [F; 2],
        point: F::Vec3,
        measure: "solid angle",
    }
}
