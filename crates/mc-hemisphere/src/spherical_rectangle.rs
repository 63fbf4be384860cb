//! Uniform directions over the solid angle of a rectangle (Ureña, Fajardo and King 2013), and
//! the inverse.

use mc_core::{Float, Sampler, Vector3, kernels, safe_sqrt};

use crate::clamp_uniform;
use crate::error::WarpError;

/// √(a² + b²) through the values scaled by max(|a|, |b|), so that the squares of coordinates
/// near the foot of a rectangle just above the point (10⁻²³ and below, in f32) do not
/// underflow to 0.
#[inline]
fn hypot<F: Float>(a: F, b: F) -> F {
    let m = a.abs().max(b.abs());
    if m == F::ZERO {
        return F::ZERO;
    }
    let (a, b) = (a / m, b / m);
    m * kernels::sqrt(a * a + b * b)
}

/// y_b/r_b − y_a/r_a with r = √(d² + y²) and y_b − y_a = `width` ≥ 0 given exactly: when y_a
/// and y_b have the same sign the difference is (d/r_a)(d/r_b)·width·(y_a + y_b)/(y_b r_a +
/// y_a r_b), which does not cancel (and underflows only where the exact value does);
/// otherwise the two terms have opposite signs and are subtracted directly.
#[inline]
fn eta_difference<F: Float>(ya: F, yb: F, width: F, d: F) -> F {
    let ra = hypot(d, ya);
    let rb = hypot(d, yb);
    if (ya > F::ZERO && yb > F::ZERO) || (ya < F::ZERO && yb < F::ZERO) {
        (d / ra) * (d / rb) * width * (ya + yb) / (yb * ra + ya * rb)
    } else {
        yb / rb - ya / ra
    }
}

/// (η_d(y) − η_d(y₀))/(η_d(y₁) − η_d(y₀)) for y₀ ≤ y ≤ y₁, the fraction of the segment's
/// η-range below y. Where the range underflows (y₀, y₁ of one sign and d/|y| below about
/// 10⁻¹⁹ in f32), its d → 0 limit, η ≈ ±(1 − d²/(2y²)):
/// (1/y₀² − 1/y²)/(1/y₀² − 1/y₁²) = (y − y₀)(y + y₀)·y₁²/(y²·(y₁ − y₀)(y₁ + y₀)), relative
/// error O(d²/y²).
#[inline]
fn eta_fraction<F: Float>(y0: F, y: F, y1: F, width: F, d: F) -> F {
    let total = eta_difference(y0, y1, width, d);
    if total >= F::min_positive_value() / F::epsilon() {
        return eta_difference(y0, y, y - y0, d) / total;
    }
    // Only a same-signed segment far from the foot (|y| ≥ |y₀| > 0) gets here.
    if y == F::ZERO {
        return F::ZERO;
    }
    let (a, b) = ((y - y0) / y, (y + y0) / y);
    a * b * (y1 / width) * (y1 / (y1 + y0))
}

/// 1 − y/√(d² + y²), as (d/r)·(d/(r + y)) where the subtraction would cancel (y > 0).
#[inline]
fn one_minus_eta<F: Float>(y: F, d: F) -> F {
    let r = hypot(d, y);
    if y > F::ZERO {
        (d / r) * (d / (r + y))
    } else {
        F::ONE - y / r
    }
}

/// 1 + y/√(d² + y²), as (d/r)·(d/(r − y)) where the addition would cancel (y < 0).
#[inline]
fn one_plus_eta<F: Float>(y: F, d: F) -> F {
    let r = hypot(d, y);
    if y < F::ZERO {
        (d / r) * (d / (r - y))
    } else {
        F::ONE + y / r
    }
}

/// The solid angle of the axis-aligned rectangle [x₀, x₁] × [y₀, y₀ + wy] at height h, with
/// wx = x₁ − x₀ (possibly rounded: it only scales the triple products, by its relative error),
/// by whichever of two exact decompositions rounds less for this rectangle:
/// - two triangles by Van Oosterom–Strackee, each triple product h·wx·wy exactly (the edges
///   are axis-aligned), so tiny and thin rectangles keep their relative precision; its
///   rounding grows as ε|p||q||r|·T/(T² + D²) per triangle, large for a triangle that is
///   nearly a great half-circle (the halves of a rectangle covering most of the hemisphere);
/// - the four signed rectangles with a corner at the foot of the perpendicular,
///   Ω = Σ ± atan(xy/(h√(x² + y² + h²))), whose rounding is ε Σ |terms|, small exactly when
///   the rectangle is large and near the foot, where the first one is weak.
#[inline]
fn rectangle_solid_angle<F: Float>(x0: F, y0: F, x1: F, wx: F, wy: F, h: F) -> F {
    let y1 = y0 + wy;
    let v00 = F::Vec3::new(x0, y0, h);
    let v10 = F::Vec3::new(x1, y0, h);
    let v11 = F::Vec3::new(x1, y1, h);
    let v01 = F::Vec3::new(x0, y1, h);
    let triple = h * wx * wy;
    let (l00, l10, l11, l01) = (v00.length(), v10.length(), v11.length(), v01.length());
    let d1 = l00 * l10 * l11 + v00.dot(v10) * l11 + v00.dot(v11) * l10 + v10.dot(v11) * l00;
    let d2 = l00 * l11 * l01 + v00.dot(v11) * l01 + v00.dot(v01) * l11 + v11.dot(v01) * l00;
    let by_triangles = F::TWO * (triple.atan2(d1) + triple.atan2(d2));
    // A denominator within its own rounding (8ε·|p||q||r|) of 0 has no reliable sign, and
    // atan2 then jumps between 0 and π (the triangles of a rectangle just above the point,
    // where D = 4√2·h² vanishes in `F` while T = 4h does not): no bound, the foot sum is used.
    let triangle_bound = |l: F, d: F| {
        if d.abs() <= F::from_f64(8.0) * F::epsilon() * l {
            F::infinity()
        } else {
            l * triple / (triple * triple + d * d)
        }
    };
    let triangle_rounding =
        triangle_bound(l00 * l10 * l11, d1) + triangle_bound(l00 * l11 * l01, d2);
    let foot = |x: F, y: F, l: F| (x * y).atan2(h * l);
    let terms = [
        foot(x1, y1, l11),
        foot(x0, y1, l01),
        foot(x1, y0, l10),
        foot(x0, y0, l00),
    ];
    let foot_rounding = terms[0].abs() + terms[1].abs() + terms[2].abs() + terms[3].abs();
    // The triangle bound carries a factor 4 (four products in D) against the foot sum's 1;
    // a NaN estimate (0/0 for a degenerate triangle) keeps the triangles.
    if foot_rounding < F::from_f64(8.0) * triangle_rounding {
        (terms[0] - terms[1]) - (terms[2] - terms[3])
    } else {
        by_triangles
    }
}

/// Uniform directions over the solid angle a rectangle subtends at the shading point (the
/// origin), by the method of Ureña, Fajardo and King, "An Area-Preserving Parametrization for
/// Spherical Rectangles" (2013), with the equations rewritten to stay exact for tiny
/// rectangles.
///
/// The rectangle is the corner s plus [0, 1]·e_x + [0, 1]·e_y (all relative to the shading
/// point). In its frame (x̂ = e_x/|e_x|, ŷ = e_y/|e_y|, ẑ = ±x̂ × ŷ with s·ẑ = h > 0) it is
/// [x₀, x₁] × [y₀, y₁] at height h. The solid angle of [0, x] × [0, y] is asin(η(y)·σ(x)) with
/// σ(x) = x/√(x² + h²), η(y) = y/√(y² + h²), so u₀ picks the x whose sub-rectangle [x₀, x] has
/// solid angle u₀Ω by solving asin(η₁σ) − asin(η₀σ) = Θ := Θ₀ + u₀Ω in closed form,
/// x = h·sin Θ/√(N² − (1 − η₀²) sin²Θ), N = (η₁ − η₀) + η₀(1 − cos Θ);
/// then u₁ picks y uniformly in η_d(y) = y/√(d² + y²), d = √(x² + h²) (Ureña's second step).
///
/// **What differs from pbrt-v4**, which falls back to area sampling below 10⁻³ sr while still
/// reporting 1/Ω: nothing here forms the angle sum γ₀ + γ₁ + γ₂ + γ₃ − 2π. Ω is the sum of two Van
/// Oosterom–Strackee triangles whose triple products are h·w_x·w_y exactly (or, for a rectangle
/// near the foot of the perpendicular, where those triangles are nearly great half-circles, the
/// four signed foot rectangles; the one with the smaller rounding bound is used); η₁ − η₀ is
/// computed from the exact width (no cancellation for a thin rectangle); 1 − cos Θ is 2 sin²(Θ/2);
/// the factor of N² − (1 − η₀²) sin²Θ that vanishes at grazing angles is rewritten from the solid
/// angle of the half-infinite strip beyond the sampled edge; 1 ± η come from forms without
/// cancellation, and the coordinates are clamped to the rectangle against the last rounding.
/// Where |Θ| > π/2 (a rectangle across the foot covering most of the hemisphere, down to
/// 10⁻³⁰ above the point in f32) N and sin Θ come from the angle β = π − |Θ| measured from
/// the far edge, not from Θ ≈ ±π. Coordinates are rescaled by the rectangle's extent and
/// lengths are taken through scaled coordinates, so nothing overflows or underflows; a
/// Van Oosterom–Strackee denominator within its own rounding of 0 is never trusted for its
/// sign. The
/// positions inside the rectangle are then accurate to a few ε of direction, and the density stays
/// exactly 1/Ω at 10⁻¹⁰ sr.
///
/// **Density** 1/Ω with respect to **solid angle** inside the rectangle, 0 outside
/// (membership: the ray's hit point within 16ε of angle of the rectangle, which every
/// sample passes). **Inverse**: the hit point (x, y) of the direction on the plane; u₀ =
/// Ω([x₀, x] × [y₀, y₁])/Ω, u₁ = (η_d(y) − η_d(y₀))/(η_d(y₁) − η_d(y₀)); within a few ε
/// times 1/(angular size) of the input (the unit directions carry an absolute error of ε).
///
/// ```
/// use mc_hemisphere::{Sampler, SphericalRectangle};
/// use mc_core::glam::DVec3;
///
/// // The unit square centred 1 above the point: Ω = 4·asin(1/5).
/// let rect = SphericalRectangle::<f64>::new(DVec3::new(-0.5, -0.5, 1.0), DVec3::X, DVec3::Y)?;
/// assert!((rect.solid_angle() - 4.0 * 0.2f64.asin()).abs() <= 1e-15);
/// let (w, pdf) = rect.sample_with_pdf([0.2, 0.9]);
/// assert_eq!(pdf, rect.pdf(w));
/// let hit = w * (1.0 / w.z);
/// assert!(hit.x.abs() <= 0.5 && hit.y.abs() <= 0.5);
/// let u = rect.invert(w);
/// assert!((u[0] - 0.2).abs() <= 1e-14 && (u[1] - 0.9).abs() <= 1e-14);
/// assert!(SphericalRectangle::<f64>::new(DVec3::new(0.0, 0.0, 0.0), DVec3::X, DVec3::Y).is_err());
/// # Ok::<(), mc_hemisphere::WarpError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphericalRectangle<F: Float> {
    /// x̂, ŷ, ẑ in world space; ẑ points from the shading point toward the plane.
    axes: [F::Vec3; 3],
    /// The rectangle [x0, x0 + wx] × [y0, y0 + wy] at height h, all divided by its extent.
    x0: F,
    y0: F,
    wx: F,
    wy: F,
    h: F,
    /// η₀ = η(y₀) and η₁ − η₀ at d = h.
    eta0: F,
    delta_eta: F,
    /// η₁ = η(y₁), κ₀ = √(1 − η₀²), κ₁ = √(1 − η₁²) at d = h.
    eta1: F,
    kappa0: F,
    kappa1: F,
    /// γ₀ = acos(−η₀) and 1 + η₀ = 2 sin²(γ₀/2), for Θ near ±π (see `sample`).
    gamma0: F,
    one_plus_eta0: F,
    /// The solid angles of the half-infinite strips (−∞, x₀] × [y₀, y₁] and [x₁, ∞) × [y₀, y₁].
    omega_left: F,
    omega_right: F,
    /// The signed solid angle of [0, x₀] × [y₀, y₁].
    theta0: F,
    solid_angle: F,
    density: F,
}

impl<F: Float> SphericalRectangle<F> {
    /// The rectangle with corner `corner` and edges `edge_x`, `edge_y` (orthogonal), all
    /// relative to the shading point.
    ///
    /// The edge directions are used as given, except that ŷ is re-orthogonalized against x̂
    /// (a change of at most the 16ε the orthogonality test allows).
    ///
    /// # Errors
    /// [`WarpError::NonFiniteVector`] for a NaN or infinite coordinate (index 0 the corner, 1
    /// and 2 the edges); [`WarpError::ZeroVector`] for a zero edge;
    /// [`WarpError::NonOrthogonalEdges`] when |cos| between the edges exceeds 16ε;
    /// [`WarpError::PointOnPlane`] when the shading point is on the rectangle's plane (the
    /// distance rounds to 0); [`WarpError::ZeroSolidAngle`] when Ω is 0 in `F` or 1/Ω
    /// overflows.
    pub fn new(corner: F::Vec3, edge_x: F::Vec3, edge_y: F::Vec3) -> Result<Self, WarpError> {
        let given = [corner, edge_x, edge_y];
        for (index, v) in given.iter().enumerate() {
            if !(v.x().is_finite() && v.y().is_finite() && v.z().is_finite()) {
                return Err(WarpError::NonFiniteVector {
                    index,
                    vector: v.to_array().map(Float::into_f64),
                });
            }
        }
        for (index, v) in given.iter().enumerate().skip(1) {
            if v.x() == F::ZERO && v.y() == F::ZERO && v.z() == F::ZERO {
                return Err(WarpError::ZeroVector { index });
            }
        }
        // Lengths through the cube-scaled vectors (no overflow or underflow of the squares).
        let unit_and_length = |v: F::Vec3| {
            let m = v.x().abs().max(v.y().abs()).max(v.z().abs());
            let scaled = F::Vec3::new(v.x() / m, v.y() / m, v.z() / m);
            let l = scaled.length();
            (scaled * (F::ONE / l), l * m)
        };
        let (x_axis, wx) = unit_and_length(edge_x);
        let (y_axis, wy) = unit_and_length(edge_y);
        let cosine = x_axis.dot(y_axis);
        if !(cosine.abs() <= F::from_f64(16.0) * F::epsilon()) {
            return Err(WarpError::NonOrthogonalEdges {
                cosine: cosine.into_f64(),
            });
        }
        let y_axis = y_axis - x_axis * cosine;
        let y_axis = y_axis * (F::ONE / y_axis.length());
        let z_axis = x_axis.cross(y_axis);
        let z_axis = z_axis * (F::ONE / z_axis.length());
        let distance = corner.dot(z_axis);
        if !(distance != F::ZERO) {
            return Err(WarpError::PointOnPlane {
                distance: distance.into_f64(),
            });
        }
        let z_axis = if distance < F::ZERO { -z_axis } else { z_axis };
        let (x0, y0, h) = (corner.dot(x_axis), corner.dot(y_axis), distance.abs());
        // Rescale by the extent so that squares and triple products stay in range.
        let extent = x0
            .abs()
            .max((x0 + wx).abs())
            .max(y0.abs())
            .max((y0 + wy).abs())
            .max(h);
        let (x0, y0, wx, wy, h) = (
            x0 / extent,
            y0 / extent,
            wx / extent,
            wy / extent,
            h / extent,
        );
        let solid_angle = rectangle_solid_angle(x0, y0, x0 + wx, wx, wy, h);
        let density = F::ONE / solid_angle;
        if !(solid_angle > F::ZERO && density.is_finite()) {
            return Err(WarpError::ZeroSolidAngle {
                solid_angle: solid_angle.into_f64(),
            });
        }
        let y1 = y0 + wy;
        let (r_y0, r_y1) = (
            kernels::sqrt(y0 * y0 + h * h),
            kernels::sqrt(y1 * y1 + h * h),
        );
        let (eta0, eta1) = (y0 / r_y0, y1 / r_y1);
        let (kappa0, kappa1) = (h / r_y0, h / r_y1);
        // The half-infinite strips as spherical triangles with the vertex at infinity ±x̂
        // (Van Oosterom–Strackee): the triple product is h·wy exactly and, on the side where
        // each is used (x₀ < 0, resp. x₁ > 0), every term of the denominator is positive.
        let strip = |x: F, sign: F| {
            let (ra, rb) = (
                kernels::sqrt(x * x + y0 * y0 + h * h),
                kernels::sqrt(x * x + y1 * y1 + h * h),
            );
            let denominator = ra * rb + (x * x + y0 * y1 + h * h) + sign * x * (ra + rb);
            F::TWO * (h * wy).atan2(denominator)
        };
        let omega_left = strip(x0, -F::ONE);
        let omega_right = strip(x0 + wx, F::ONE);
        let delta_eta = eta_difference(y0, y1, wy, h);
        let gamma0 = kappa0.atan2(-eta0);
        let one_plus_eta0 = one_plus_eta(y0, h);
        // Θ₀ = atan(p₁) − atan(p₀), p_i = x₀y_i/(h r_i), r_i = √(x₀² + y_i² + h²), as one
        // atan2 of (p₁ − p₀, 1 + p₀p₁) scaled by h² r₀ r₁, with p₁ − p₀ from the stable
        // difference of y/r at d₀ = √(x₀² + h²).
        let d0 = kernels::sqrt(x0 * x0 + h * h);
        let r0 = kernels::sqrt(d0 * d0 + y0 * y0);
        let r1 = kernels::sqrt(d0 * d0 + y1 * y1);
        let theta0 = (x0 * h * r0 * r1 * eta_difference(y0, y1, wy, d0))
            .atan2(h * h * r0 * r1 + x0 * x0 * y0 * y1);
        Ok(Self {
            axes: [x_axis, y_axis, z_axis],
            x0,
            y0,
            wx,
            wy,
            h,
            eta0,
            delta_eta,
            eta1,
            kappa0,
            kappa1,
            gamma0,
            one_plus_eta0,
            omega_left,
            omega_right,
            theta0,
            solid_angle,
            density,
        })
    }

    /// The solid angle Ω, in steradians.
    #[inline]
    pub fn solid_angle(&self) -> F {
        self.solid_angle
    }

    /// The density 1/Ω inside the rectangle, per steradian.
    #[inline]
    pub fn density(&self) -> F {
        self.density
    }

    /// The rectangle's frame (x̂, ŷ, ẑ) in world space; ẑ points from the shading point toward
    /// the rectangle's plane.
    #[inline]
    pub fn axes(&self) -> [F::Vec3; 3] {
        self.axes
    }

    /// The hit point (x, y) of a direction on the plane z = h of the local frame, or `None`
    /// for a direction that does not go toward the plane.
    #[inline]
    fn hit(&self, w: F::Vec3) -> Option<(F, F)> {
        let [x_axis, y_axis, z_axis] = self.axes;
        let lz = w.dot(z_axis);
        if !(lz > F::ZERO) {
            return None;
        }
        let t = self.h / lz;
        let (x, y) = (w.dot(x_axis) * t, w.dot(y_axis) * t);
        if x.is_finite() && y.is_finite() {
            Some((x, y))
        } else {
            None
        }
    }

    /// Whether a unit direction lies in the spherical rectangle, within 16ε of angle.
    #[inline]
    pub fn contains(&self, w: F::Vec3) -> bool {
        let Some((x, y)) = self.hit(w) else {
            return false;
        };
        let x1 = self.x0 + self.wx;
        let y1 = self.y0 + self.wy;
        let xc = x.max(self.x0).min(x1);
        let yc = y.max(self.y0).min(y1);
        // 16ε of angle at the (clamped) hit point is 16ε·r²/h along the plane.
        let tol = F::from_f64(16.0) * F::epsilon() * (xc * xc + yc * yc + self.h * self.h) / self.h;
        x >= self.x0 - tol && x <= x1 + tol && y >= self.y0 - tol && y <= y1 + tol
    }
}

impl<F: Float> Sampler<F> for SphericalRectangle<F> {
    type Uniform = [F; 2];
    type Point = F::Vec3;

    fn sample(&self, u: [F; 2]) -> F::Vec3 {
        mc_core::debug_assert_canonical!(u);
        let (x0, y0, h) = (self.x0, self.y0, self.h);
        let (x1, y1) = (x0 + self.wx, y0 + self.wy);
        // Step 1: the x whose sub-rectangle [x₀, x] has solid angle u₀Ω.
        let theta = self.theta0 + u[0] * self.solid_angle;
        // Θ ∈ (−π, π), so Θ/(4π) ∈ (−¼, ¼): one exact-in-turns evaluation gives sin Θ and
        // 1 − cos Θ = 2 sin²(Θ/2).
        let (sin_half, cos_half) = kernels::sin_cos_turns(theta * F::INV_FOUR_PI);
        let sin_theta = F::TWO * sin_half * cos_half;
        let n = self.delta_eta + self.eta0 * (F::TWO * sin_half * sin_half);
        // x/h = sin Θ/√((N − κ₀ sin Θ)(N + κ₀ sin Θ)), κ₀ = √(1 − η₀²). One factor is
        // N + κ₀|sin Θ| (no cancellation); the other, N − κ₀|sin Θ|, vanishes as |x| → ∞ (grazing
        // angles) and is rewritten as sin β₁ − sin(β₀ ± Θ) = 2 sin(Φ/2)·cos(β₁ − Φ/2), where
        // Φ = the solid angle from the sampled edge out to infinity on the side of x:
        // Ω([x₁, ∞)) + (1 − u₀)Ω for Θ ≥ 0, Ω((−∞, x₀]) + u₀Ω for Θ < 0, sums of positive
        // terms. Which side is as random as u only for a rectangle straddling the foot of the
        // perpendicular, and is chosen by a blend of finite values.
        let left = kernels::sign_bit_as_unit(theta);
        let phi = kernels::blend(
            left,
            self.omega_left + u[0] * self.solid_angle,
            self.omega_right + (F::ONE - u[0]) * self.solid_angle,
        );
        // Φ ∈ [0, π): Φ/(4π) ∈ [0, ¼).
        let (sin_half_phi, cos_half_phi) = kernels::sin_cos_turns(phi * F::INV_FOUR_PI);
        let small = F::TWO * sin_half_phi * (self.kappa1 * cos_half_phi + self.eta1 * sin_half_phi);
        // Where |Θ| > π/2 (only a rectangle across the foot in y, y₀ < 0 < y₁, gets there),
        // Θ = ±(π − β) with β = Φ + γ₀ + γ₁, γ₁ = acos η₁, γ₀ = acos(−η₀): then
        // N = η₁ − η₀ cos Θ = cos γ₁ − cos γ₀ cos β
        //   = 2 sin(ψ/2)·sin(ψ/2 + γ₁) + (1 + η₀) cos β, ψ = Φ + γ₀,
        // and sin Θ = ±sin β, both without the cancellation of Θ₀ + u₀Ω ≈ ∓π and of
        // Δη + η₀·2 sin²(Θ/2) ≈ 2 − 2 that make them useless for a rectangle just above the
        // point. The case is chosen by a blend of finite values.
        let psi = phi + self.gamma0;
        let (sin_half_psi, cos_half_psi) = kernels::sin_cos_turns(psi * F::INV_FOUR_PI);
        let sin_psi = F::TWO * sin_half_psi * cos_half_psi;
        let cos_psi = F::ONE - F::TWO * sin_half_psi * sin_half_psi;
        let sin_beta = sin_psi * self.eta1 + cos_psi * self.kappa1;
        let cos_beta = cos_psi * self.eta1 - sin_psi * self.kappa1;
        let n_far = F::TWO * sin_half_psi * (sin_half_psi * self.eta1 + cos_half_psi * self.kappa1)
            + self.one_plus_eta0 * cos_beta;
        let far = kernels::sign_bit_as_unit(F::FRAC_PI_2 - theta.abs());
        let sin_theta = kernels::blend(far, kernels::blend(left, -sin_beta, sin_beta), sin_theta);
        let n = kernels::blend(far, n_far, n);
        let large = n + self.kappa0 * sin_theta.abs();
        // small·large is 0 only by underflow far out at grazing angles, where the clamp puts
        // x on the far edge (a NaN from 0/0 goes to x₀).
        let x = h * sin_theta / kernels::sqrt(small * large);
        let x = if x > x0 {
            if x < x1 { x } else { x1 }
        } else {
            x0
        };
        // Step 2: y uniform in η_d(y) = y/√(d² + y²).
        let d = hypot(x, h);
        let eta_y0 = y0 / hypot(d, y0);
        let eta = eta_y0 + u[1] * eta_difference(y0, y1, self.wy, d);
        let one_minus = (F::ONE - u[1]) * one_minus_eta(y0, d) + u[1] * one_minus_eta(y1, d);
        let one_plus = (F::ONE - u[1]) * one_plus_eta(y0, d) + u[1] * one_plus_eta(y1, d);
        // The two square roots apart: their product may underflow where each is representable.
        let y = eta * d / (safe_sqrt(one_minus) * safe_sqrt(one_plus));
        let y = if y > y0 {
            if y < y1 { y } else { y1 }
        } else {
            y0
        };
        // (x, y, h) scaled by its largest coordinate before normalizing: near the foot of a
        // rectangle just above the point all three are tiny and their squares underflow.
        let m = x.abs().max(y.abs()).max(h);
        let (x, y, h) = (x / m, y / m, h / m);
        let [x_axis, y_axis, z_axis] = self.axes;
        let w = x_axis * x + y_axis * y + z_axis * h;
        w * (F::ONE / w.length())
    }

    /// 1/Ω per unit solid angle inside the rectangle ([`SphericalRectangle::contains`]), else 0.
    #[inline]
    fn pdf(&self, w: F::Vec3) -> F {
        if self.contains(w) {
            self.density
        } else {
            F::ZERO
        }
    }

    fn invert(&self, w: F::Vec3) -> [F; 2] {
        let Some((x, y)) = self.hit(w) else {
            return [F::ZERO, F::ZERO];
        };
        let (x0, y0, h) = (self.x0, self.y0, self.h);
        let (x1, y1) = (x0 + self.wx, y0 + self.wy);
        let x = x.max(x0).min(x1);
        let y = y.max(y0).min(y1);
        // The sub-rectangle [x₀, x] by its corners, not x₀ + (x − x₀): near the foot of a
        // rectangle just above the point x is tiny and x − x₀ rounds it away.
        let u0 = rectangle_solid_angle(x0, y0, x, x - x0, self.wy, h) * self.density;
        let d = hypot(x, h);
        let u1 = eta_fraction(y0, y, y1, self.wy, d);
        [clamp_uniform(u0), clamp_uniform(u1)]
    }

    #[inline]
    fn sample_with_pdf(&self, u: [F; 2]) -> (F::Vec3, F) {
        mc_core::debug_assert_canonical!(u);
        (self.sample(u), self.density)
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for SphericalRectangle<F> {
        uniform: [F; 2],
        point: F::Vec3,
        measure: "solid angle",
    }
}
