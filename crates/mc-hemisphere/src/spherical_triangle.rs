//! Uniform directions over the solid angle of a triangle (Arvo 1995), and the inverse.

use mc_core::{Float, Sampler, Vector3, kernels, safe_sqrt};

use crate::clamp_uniform;
use crate::error::WarpError;

/// `v / max|vᵢ|`: the same direction with its largest component ±1, so that lengths, products
/// and triple products can neither overflow nor underflow, and nearby directions stay nearby
/// (their differences stay small and exact).
#[inline]
pub(crate) fn cube_scaled<F: Float>(v: F::Vec3) -> F::Vec3 {
    let m = v.x().abs().max(v.y().abs()).max(v.z().abs());
    F::Vec3::new(v.x() / m, v.y() / m, v.z() / m)
}

/// det[p, q, r] = (p − r)·((q − r) × r): for nearby vectors the differences are exact or nearly
/// so and carry the small triple product with full relative precision, where p·(q × r) would
/// cancel.
#[inline]
pub(crate) fn det_near<F: Float>(p: F::Vec3, q: F::Vec3, r: F::Vec3) -> F {
    (p - r).dot((q - r).cross(r))
}

/// 1 − cos of the angle between two nonzero vectors, without cancellation for small angles:
/// |(p − q) × q|²/(|p||q|(|p||q| + p·q)) when p·q > 0 (that is sin²/(1 + cos)), else
/// 1 − p·q/(|p||q|), which does not cancel there.
#[inline]
fn one_minus_cos_between<F: Float>(p: F::Vec3, q: F::Vec3) -> F {
    let lengths = p.length() * q.length();
    let dot = p.dot(q);
    if dot > F::ZERO {
        (p - q).cross(q).length_squared() / (lengths * (lengths + dot))
    } else {
        F::ONE - dot / lengths
    }
}

#[inline]
fn clamp_unit_interval<F: Float>(s: F) -> F {
    // NaN (a 0/0 that only a rounding of an impossible configuration could produce) goes to 0.
    if s > F::ZERO {
        if s < F::ONE { s } else { F::ONE }
    } else {
        F::ZERO
    }
}

/// Uniform directions over the spherical triangle that a triangle (a, b, c) subtends at the
/// origin (the vertices relative to the shading point), by Arvo's method ("Stratified Sampling
/// of Spherical Triangles", 1995), reformulated so that it holds from 10⁻¹⁰ sr to nearly 2π.
///
/// With unit vertices A, B, C (oriented so that det[A, B, C] > 0, and labelled so that AC is
/// the shortest edge), Ω = 2·atan2(det[A, B, C],
/// 4 − d_AB − d_AC − d_BC) with d_XY = 1 − X·Y (Van Oosterom–Strackee); u₀ picks the point
/// C' = P/|P|, P = (1 − s)A + sC, whose sub-triangle ABC' has solid angle u₀Ω; u₁ then picks
/// 1 − cos θ = u₁(1 − B·C') along the arc from B to C'.
///
/// **How the rounding is handled.** pbrt-v4 solves for cos |AC'| from the angles α + β + γ − π
/// and crashes (`CHECK(!IsNaN(cosBp))`, its issues #211 and #134) when the triangle covers most
/// of the hemisphere; the angle sum also loses all precision for tiny triangles. Here:
/// - Ω comes from Van Oosterom–Strackee with the triple product det[a − c, b − c, c] (no
///   cancellation for nearby vertices) and each d_XY as sin²/(1 + cos) from a cross product
///   of a difference, never 1 − cos: 4.99999999975·10⁻¹¹ sr is reproduced to 10⁻¹⁵ in f64.
/// - The sub-triangle ABP has tan(u₀Ω/2) = s·det / ((2 − d_AB)(|P| + 1 − s) + s(2 − d_AC −
///   d_BC)) (Van Oosterom–Strackee again, P unnormalized), which squared is *linear* in s:
///   s = 2β(α − β d_AC)/(α² − 2β² d_AC) with β = sin h·(2 − d_AB),
///   α = det·cos h − sin h·(d_AB − d_AC − d_BC), h = u₀Ω/2. (sin h, cos h) come from
///   [`kernels::sin_cos_turns`] of u₀Ω/(4π). α and β are scaled by |α| + β (> 0 since det > 0)
///   so nothing underflows for tiny triangles. There is no angle sum, no arccos and no square
///   root of a difference; s is clamped to [0, 1] against rounding (NaN, only possible for a
///   configuration the constructor refuses, goes to 0).
/// - 1 − B·C' = |C' − B|²/2 and the tangent C' − (C'·B)B = (C' − B) + (1 − B·C')B are
///   computed from the difference C' − B, precise for tiny triangles; 1 + cos θ along the arc
///   from |C' + B|²/2, precise when the arc is nearly a half circle. When C' is B's antipode
///   to the last bit (a triangle within rounding of a hemisphere) that tangent vanishes and the
///   tangent toward the pole of the great circle AC (inside the triangle) is used instead.
///
/// **Density** 1/Ω with respect to **solid angle** inside the triangle, 0 outside. Membership:
/// the three edge planes, each as the sine of the distance det[X, Y, w]/|X × Y| (computed from
/// differences) ≥ −16ε, which every sample passes.
///
/// **Inverse** (as pbrt-v4's `InvertSphericalTriangleSample`): s from the intersection of the
/// great circle through B and w with AC, s = det[A, B, w]/(det[A, B, w] + det[B, C, w]); u₀ =
/// Ω(ABP)/Ω by the formula above; u₁ = |w − B|²/|C' − B|². The round trip is within a few ε
/// times 1/(angular size) of the triangle (the unit vectors themselves carry an absolute error
/// of ε); see the tests for the measured worst cases.
///
/// ```
/// use mc_hemisphere::{Sampler, SphericalTriangle};
/// use mc_core::glam::DVec3;
/// use core::f64::consts::FRAC_PI_2;
///
/// let octant = SphericalTriangle::<f64>::new(DVec3::X, DVec3::Y, DVec3::Z)?;
/// assert!((octant.solid_angle() - FRAC_PI_2).abs() <= 1e-15);
/// let (w, pdf) = octant.sample_with_pdf([0.3, 0.8]);
/// assert!(w.x >= 0.0 && w.y >= 0.0 && w.z >= 0.0);
/// assert_eq!(pdf, octant.pdf(w));
/// let u = octant.invert(w);
/// assert!((u[0] - 0.3).abs() <= 1e-14 && (u[1] - 0.8).abs() <= 1e-14);
///
/// let tiny = SphericalTriangle::<f64>::new(
///     DVec3::new(1.0, 0.0, 1e5), DVec3::new(0.0, 1.0, 1e5), DVec3::new(0.0, 0.0, 1e5))?;
/// assert!((tiny.solid_angle() - 4.99999999975e-11).abs() <= 1e-25);
/// assert!(SphericalTriangle::<f64>::new(DVec3::X, DVec3::Y, DVec3::new(1.0, 1.0, 0.0)).is_err());
/// # Ok::<(), mc_hemisphere::WarpError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphericalTriangle<F: Float> {
    /// Unit A, B, C, positively oriented.
    vertices: [F::Vec3; 3],
    /// det[A, B, C] > 0.
    triple: F,
    /// 1 − A·B, 1 − A·C, 1 − B·C.
    d_ab: F,
    d_ac: F,
    d_bc: F,
    /// |A × B|, |B × C|, |C × A|.
    edge_sines: [F; 3],
    solid_angle: F,
    /// Ω/(4π): h/(2π) per unit u₀.
    solid_angle_turns: F,
    density: F,
    /// Unit tangent at B toward the pole of the great circle AC (inside the triangle).
    fallback_tangent: F::Vec3,
}

impl<F: Float> SphericalTriangle<F> {
    /// The triangle with vertices a, b, c, given relative to the shading point (the origin);
    /// their lengths do not matter, only their directions. The vertices are kept in the order
    /// given when det[a, b, c] > 0, and as (c, b, a) otherwise, then rotated so that the edge
    /// AC is the shortest (see [`SphericalTriangle::vertices`]); the distribution is the same
    /// whatever the order.
    ///
    /// # Errors
    /// [`WarpError::NonFiniteVector`] for a NaN or infinite coordinate;
    /// [`WarpError::ZeroVector`] for a vertex at the shading point;
    /// [`WarpError::DegenerateTriangle`] when the three directions are coplanar with the
    /// shading point in `F` (collinear as seen from it: zero solid angle, or the ambiguous
    /// "half sphere" of three directions on a great circle), or the solid angle is so small
    /// that 1/Ω overflows.
    pub fn new(a: F::Vec3, b: F::Vec3, c: F::Vec3) -> Result<Self, WarpError> {
        let given = [a, b, c];
        for (index, v) in given.iter().enumerate() {
            if !(v.x().is_finite() && v.y().is_finite() && v.z().is_finite()) {
                return Err(WarpError::NonFiniteVector {
                    index,
                    vector: v.to_array().map(Float::into_f64),
                });
            }
            if v.x() == F::ZERO && v.y() == F::ZERO && v.z() == F::ZERO {
                return Err(WarpError::ZeroVector { index });
            }
        }
        let [mut sa, sb, mut sc] = given.map(cube_scaled::<F>);
        let mut triple = det_near::<F>(sa, sb, sc);
        if triple < F::ZERO {
            core::mem::swap(&mut sa, &mut sc);
            triple = -triple;
        }
        let (la, lb, lc) = (sa.length(), sb.length(), sc.length());
        // The scaled vectors have lengths in [1, √3]: no overflow or underflow below.
        let triple = triple / (la * lb * lc);
        if !(triple > F::ZERO) {
            return Err(WarpError::DegenerateTriangle { measure: 0.0 });
        }
        let d_ab = one_minus_cos_between(sa, sb);
        let d_bc = one_minus_cos_between(sb, sc);
        let d_ca = one_minus_cos_between(sc, sa);
        // Rotate the labels (keeping the orientation) so that AC is the shortest edge: the
        // chord P = (1 − s)A + sC then stays at least cos 60° = ½ away from the origin (the
        // edges of a triangle of Ω < 2π sum to less than 2π, so the shortest is below 120°),
        // whereas for A and C nearly antipodal C' = P/|P| would amplify rounding by 1/|P|.
        let (sa, sb, sc, la, lb, lc, d_ab, d_ac, d_bc) = if d_ca <= d_ab && d_ca <= d_bc {
            (sa, sb, sc, la, lb, lc, d_ab, d_ca, d_bc)
        } else if d_ab <= d_bc {
            (sb, sc, sa, lb, lc, la, d_bc, d_ab, d_ca)
        } else {
            (sc, sa, sb, lc, la, lb, d_ca, d_bc, d_ab)
        };
        let solid_angle = F::TWO * triple.atan2(F::from_f64(4.0) - d_ab - d_ac - d_bc);
        let density = F::ONE / solid_angle;
        if !(solid_angle > F::ZERO && density.is_finite()) {
            return Err(WarpError::DegenerateTriangle {
                measure: solid_angle.into_f64(),
            });
        }
        let unit = |v: F::Vec3, l: F| v * (F::ONE / l);
        let (ua, ub, uc) = (unit(sa, la), unit(sb, lb), unit(sc, lc));
        let edge_sines = [
            (ua - ub).cross(ub).length(),
            (ub - uc).cross(uc).length(),
            (uc - ua).cross(ua).length(),
        ];
        let pole = uc.cross(ua);
        let fallback = pole - ub * pole.dot(ub);
        let fallback_tangent = fallback * (F::ONE / fallback.length());
        Ok(Self {
            vertices: [ua, ub, uc],
            triple,
            d_ab,
            d_ac,
            d_bc,
            edge_sines,
            solid_angle,
            solid_angle_turns: solid_angle * F::INV_FOUR_PI,
            density,
            fallback_tangent,
        })
    }

    /// The unit vertex directions (A, B, C) in the positively oriented order the sampler uses:
    /// (a, b, c) normalized if det[a, b, c] > 0, else (c, b, a), rotated cyclically so that
    /// AC is the shortest edge. B is the pole of the second coordinate (u₁ = 0 maps to B) and
    /// u₀ = 0 is the edge BA.
    #[inline]
    pub fn vertices(&self) -> [F::Vec3; 3] {
        self.vertices
    }

    /// The solid angle Ω, in steradians (Van Oosterom–Strackee).
    #[inline]
    pub fn solid_angle(&self) -> F {
        self.solid_angle
    }

    /// The density 1/Ω inside the triangle, per steradian.
    #[inline]
    pub fn density(&self) -> F {
        self.density
    }

    /// Whether a unit direction lies in the spherical triangle, each edge plane with a
    /// tolerance of 16ε in the sine of the distance (every sample passes).
    #[inline]
    pub fn contains(&self, w: F::Vec3) -> bool {
        let [a, b, c] = self.vertices;
        let tol = -F::from_f64(16.0) * F::epsilon();
        det_near::<F>(a, b, w) >= tol * self.edge_sines[0]
            && det_near::<F>(b, c, w) >= tol * self.edge_sines[1]
            && det_near::<F>(c, a, w) >= tol * self.edge_sines[2]
    }

    /// The chord parameter s of the point P = (1 − s)A + sC whose sub-triangle ABP has solid
    /// angle u₀Ω.
    #[inline]
    fn chord_parameter(&self, u0: F) -> F {
        let (sin_h, cos_h) = kernels::sin_cos_turns(u0 * self.solid_angle_turns);
        let beta = sin_h * (F::TWO - self.d_ab);
        let alpha = self.triple * cos_h - sin_h * (self.d_ab - self.d_ac - self.d_bc);
        // m > 0: β = 0 only when sin h = 0, and then α = det·cos h = det > 0.
        let m = alpha.abs() + beta;
        let (alpha, beta) = (alpha / m, beta / m);
        let s = F::TWO * beta * (alpha - beta * self.d_ac)
            / (alpha * alpha - F::TWO * beta * beta * self.d_ac);
        clamp_unit_interval(s)
    }

    /// C' = P/|P| for the chord parameter s.
    #[inline]
    fn arc_point(&self, s: F) -> F::Vec3 {
        let [a, _, c] = self.vertices;
        let p = a * (F::ONE - s) + c * s;
        p * (F::ONE / p.length())
    }
}

impl<F: Float> Sampler<F> for SphericalTriangle<F> {
    type Uniform = [F; 2];
    type Point = F::Vec3;

    fn sample(&self, u: [F; 2]) -> F::Vec3 {
        mc_core::debug_assert_canonical!(u);
        let b = self.vertices[1];
        let c_prime = self.arc_point(self.chord_parameter(u[0]));
        let e = c_prime - b;
        // 1 − B·C' from the chord, and the tangent at B toward C' from the same difference.
        let d = F::HALF * e.length_squared();
        let t = e + b * d;
        let t2 = t.length_squared();
        let tangent = if t2 > F::ZERO {
            t * (F::ONE / kernels::sqrt(t2))
        } else {
            self.fallback_tangent
        };
        let x = u[1] * d;
        // 1 − cos θ = x and 1 + cos θ = 2 − x = (1 + B·C') + (1 − u₁)d, with 1 + B·C' =
        // |C' + B|²/2 from the sum: sin θ = √(x(2 − x)) has no 1 − cos² cancellation at either
        // end of the arc, even when C' is nearly B's antipode (2 − x formed directly would
        // lose ε/(1 + B·C') there). The safe root absorbs a negative rounding.
        let one_plus_cos = F::HALF * (c_prime + b).length_squared() + (F::ONE - u[1]) * d;
        let sin_theta = safe_sqrt(x * one_plus_cos);
        let w = b * (F::ONE - x) + tangent * sin_theta;
        w * (F::ONE / w.length())
    }

    /// 1/Ω per unit solid angle inside the triangle ([`SphericalTriangle::contains`]), else 0.
    #[inline]
    fn pdf(&self, w: F::Vec3) -> F {
        if self.contains(w) {
            self.density
        } else {
            F::ZERO
        }
    }

    fn invert(&self, w: F::Vec3) -> [F; 2] {
        let [a, b, c] = self.vertices;
        let tau_ab = det_near::<F>(a, b, w);
        let tau_bc = det_near::<F>(b, c, w);
        let s = clamp_unit_interval(tau_ab / (tau_ab + tau_bc));
        // |P|² = 1 − 2s(1 − s)d_AC ≥ 1 − d_AC/2 > 0 (d_AC < 2 for an accepted triangle).
        let length_p = safe_sqrt(F::ONE - F::TWO * s * (F::ONE - s) * self.d_ac);
        let sub_solid_angle = F::TWO
            * (s * self.triple).atan2(
                (F::TWO - self.d_ab) * (length_p + F::ONE - s)
                    + s * (F::TWO - self.d_ac - self.d_bc),
            );
        let c_prime = self.arc_point(s);
        let arc = (c_prime - b).length_squared();
        let u1 = if arc > F::ZERO {
            (w - b).length_squared() / arc
        } else {
            F::ZERO
        };
        [
            clamp_uniform(sub_solid_angle * self.density),
            clamp_uniform(u1),
        ]
    }

    #[inline]
    fn sample_with_pdf(&self, u: [F; 2]) -> (F::Vec3, F) {
        mc_core::debug_assert_canonical!(u);
        (self.sample(u), self.density)
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for SphericalTriangle<F> {
        uniform: [F; 2],
        point: F::Vec3,
        measure: "solid angle",
    }
}
