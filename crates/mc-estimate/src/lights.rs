//! Lights seen from a shading point: sample a direction toward the light (with the radiance
//! along it and its solid-angle density), the density of any direction, the radiance of any
//! direction, and the inverse of the sampling.
//!
//! See [`Light`] for the frame every light is built in.
//!
//! (Over 600 lines: five lights behind one trait, sharing its validation and acceptance helpers;
//! each light's sample, density and inverse stay adjacent.)

use mc_core::{Float, Vector2, Vector3};
use mc_hemisphere::{
    ConcentricDisk, Frame, SphericalRectangle, SphericalTriangle, TriangleSurface, UniformCone,
};

use crate::EstimateError;

/// One direction drawn by [`Light::sample`]: where it points, what arrives along it, and its
/// density.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightSample<F: Float> {
    /// The unit direction toward the light, in the shading frame.
    pub direction: F::Vec3,
    /// The radiance arriving along `direction` (the light's emitted radiance; no visibility).
    pub radiance: F,
    /// The density of `direction` with respect to **solid angle**: finite and > 0.
    pub pdf: F,
}

/// A light as seen from one shading point (the origin of the shading frame, normal +z).
///
/// **Frame.** Every light is built *relative to one shading point, in its shading frame*: the
/// shading point is the origin and its normal is +z, as in the rest of
/// [`DirectLighting`](crate::DirectLighting). Positions (a disk's centre, a rectangle's corner,
/// a triangle's vertices) are the world positions minus the shading point, expressed in that
/// frame (see [`mc_hemisphere::Frame::to_local`]); build the light anew for each shading point
/// (a few dozen flops; the environment light instead keeps its table and is re-aimed with
/// [`EnvironmentLight::set_orientation`]). Directions below the horizon are not special to a
/// light: it samples the whole of itself, and the estimator drops the terms with cos θ ≤ 0.
///
/// | light | sampling | density (solid angle) |
/// |---|---|---|
/// | [`SphereLight`] | uniform in its cone | 1/(2π(1 − cos α)) |
/// | [`DiskLight`] | uniform by area (concentric map) | d²/(πr² · \|cos θ_light\|) |
/// | [`RectangleLight`] | by area, or uniform in solid angle ([`SphericalRectangle`]) | d²/(A · \|cos θ_light\|), or 1/Ω |
/// | [`TriangleLight`] | by area, or uniform in solid angle ([`SphericalTriangle`]) | d²/(A · \|cos θ_light\|), or 1/Ω |
/// | [`EnvironmentLight`] | ∝ radiance · sin θ over the pixels | p_uv/(2π² sin θ) |
///
/// Area lights (disk, rectangle, triangle) emit their radiance from **both** faces: a
/// one-sided light seen from behind contributes nothing, so skip it before building it.
///
/// Contract (tested for every light here):
/// - `sample(u)` is `None` or a finite unit direction with a finite density > 0, for every
///   `u ∈ [0,1)²`; `None` only on a set of measure zero (a pole of the environment map, an
///   overflowing density) or never;
/// - `pdf(ω)` is the density `sample` draws from, per unit **solid angle**, and 0 for a
///   direction that misses the light; `pdf(sample(u).direction) ≈ sample(u).pdf`;
/// - `radiance(ω)` is the emitted radiance along ω: 0 exactly when ω misses the light;
/// - `invert(ω)` is the `u` that `sample` maps to ω (`None` when ω misses).
pub trait Light<F: Float> {
    /// A direction toward the light from the uniform `u`, with its radiance and solid-angle
    /// density, or `None` where no finite density exists (a set of measure zero).
    fn sample(&self, u: [F; 2]) -> Option<LightSample<F>>;
    /// The density of a unit direction per unit solid angle; 0 if it misses the light.
    fn pdf(&self, direction: F::Vec3) -> F;
    /// The radiance arriving along a unit direction: 0 if it misses the light.
    fn radiance(&self, direction: F::Vec3) -> F;
    /// The uniform that `sample` maps to `direction`, or `None` if it misses the light.
    fn invert(&self, direction: F::Vec3) -> Option<[F; 2]>;
}

impl<F: Float, L: Light<F> + ?Sized> Light<F> for &L {
    #[inline]
    fn sample(&self, u: [F; 2]) -> Option<LightSample<F>> {
        (**self).sample(u)
    }
    #[inline]
    fn pdf(&self, direction: F::Vec3) -> F {
        (**self).pdf(direction)
    }
    #[inline]
    fn radiance(&self, direction: F::Vec3) -> F {
        (**self).radiance(direction)
    }
    #[inline]
    fn invert(&self, direction: F::Vec3) -> Option<[F; 2]> {
        (**self).invert(direction)
    }
}

/// Errors unless the radiance is finite and ≥ 0.
fn check_radiance<F: Float>(radiance: F) -> Result<(), EstimateError> {
    if radiance.is_finite() && radiance >= F::ZERO {
        Ok(())
    } else {
        Err(EstimateError::InvalidRadiance {
            radiance: radiance.into_f64(),
        })
    }
}

/// Errors unless every coordinate is finite.
fn check_finite<F: Float>(name: &'static str, v: F::Vec3) -> Result<(), EstimateError> {
    match v.to_array().into_iter().find(|c| !c.is_finite()) {
        None => Ok(()),
        Some(c) => Err(EstimateError::InvalidLightParameter {
            name,
            value: c.into_f64(),
            requirement: "finite in every coordinate",
        }),
    }
}

/// `Some(sample)` when the direction and density are finite and the density positive.
#[inline]
fn accept<F: Float>(direction: F::Vec3, radiance: F, pdf: F) -> Option<LightSample<F>> {
    let finite =
        direction.x().is_finite() && direction.y().is_finite() && direction.z().is_finite();
    if finite && pdf > F::ZERO && pdf.is_finite() {
        Some(LightSample {
            direction,
            radiance,
            pdf,
        })
    } else {
        None
    }
}

/// The area-sampling density in solid angle of a point at distance `distance` on a plane at
/// distance `height` (> 0) from the shading point: p_ω = p_A·d²/|cos θ_light| with
/// |cos θ_light| = h/d, i.e. p_A·d³/h.
#[inline]
fn area_sample_density<F: Float>(area_density: F, distance: F, height: F) -> F {
    area_density * distance * distance * (distance / height)
}

/// The same density for a unit direction whose cosine with the plane's normal is `cosine`
/// (> 0): the hit is at d = h/cos, so p_ω = p_A·d²/cos.
#[inline]
fn area_direction_density<F: Float>(area_density: F, cosine: F, height: F) -> F {
    let distance = height / cosine;
    let density = area_density * distance * distance / cosine;
    // Where the density overflows, `sample` returns `None`: the direction is never drawn.
    if density.is_finite() {
        density
    } else {
        F::ZERO
    }
}

/// A spherical light seen from the shading point: the unit direction to its centre (shading
/// frame), sin² of its angular radius, (r/d)² for a sphere of radius r at distance d, and its
/// radiance (1 unless set with [`SphereLight::with_radiance`]).
///
/// **Sampling**: uniform in the cone the sphere subtends ([`UniformCone`]); **density**
/// 1/(2π(1 − cos α)) per unit **solid angle** inside the cone, 0 outside; a direction hits the
/// light exactly when it is in the cone.
///
/// ```
/// use mc_estimate::{Light, SphereLight};
/// use glam::DVec3;
/// let light = SphereLight::from_sphere(DVec3::new(0.0, 0.0, 2.0), 1.0, 3.0)?;
/// let sample = light.sample([0.25, 0.5]).unwrap();
/// assert_eq!(sample.radiance, 3.0);
/// assert_eq!(light.pdf(sample.direction), sample.pdf);
/// assert_eq!(light.radiance(DVec3::X), 0.0);
/// # Ok::<(), mc_estimate::EstimateError>(())
/// ```
#[derive(Clone, Copy, Debug)]
pub struct SphereLight<F: Float> {
    frame: Frame<F>,
    cone: UniformCone<F>,
    radiance: F,
}

impl<F: Float> SphereLight<F> {
    /// The light of radiance 1 in the unit `direction` with sin²α = `sin_squared_angular_radius`.
    ///
    /// # Errors
    /// [`EstimateError::InvalidLightParameter`] unless `direction` is unit length (to 10⁻³)
    /// and 0 < sin² α ≤ 1 (`sin_squared_angular_radius`, sin² of an angular radius in (0°, 90°]),
    /// or if that cone is empty in `F`.
    pub fn new(direction: F::Vec3, sin_squared_angular_radius: F) -> Result<Self, EstimateError> {
        let length = direction.length();
        if !((length - F::ONE).abs() <= F::from_f64(1e-3)) {
            return Err(EstimateError::InvalidLightParameter {
                name: "direction",
                value: length.into_f64(),
                requirement: "of unit length (to 1e-3); the value is its length",
            });
        }
        let sin_squared = EstimateError::InvalidLightParameter {
            name: "sin_squared_angular_radius",
            value: sin_squared_angular_radius.into_f64(),
            requirement: "in (0, 1] (sin² of an angular radius in (0°, 90°]) and give a cone that is not empty in this precision",
        };
        if !(sin_squared_angular_radius > F::ZERO && sin_squared_angular_radius <= F::ONE) {
            return Err(sin_squared);
        }
        let cone = UniformCone::from_sin_squared_theta_max(sin_squared_angular_radius)
            .map_err(|_| sin_squared)?;
        Ok(Self {
            frame: Frame::from_normal(direction),
            cone,
            radiance: F::ONE,
        })
    }

    /// The sphere of `radius` around `centre` (relative to the shading point), emitting
    /// `radiance`: sin²α = (r/d)², d = |centre|.
    ///
    /// # Errors
    /// [`EstimateError::InvalidLightParameter`] for a non-finite centre or a radius that is
    /// not finite and > 0; [`EstimateError::InsideSphereLight`] unless d > r;
    /// [`EstimateError::InvalidRadiance`]; [`EstimateError::InvalidLightParameter`]
    /// (`"sin_squared_angular_radius"`, the value (r/d)²) if the cone is empty in `F` (r/d so
    /// small that 1 − cos α rounds to 0).
    pub fn from_sphere(centre: F::Vec3, radius: F, radiance: F) -> Result<Self, EstimateError> {
        check_finite::<F>("centre", centre)?;
        if !(radius > F::ZERO && radius.is_finite()) {
            return Err(EstimateError::InvalidLightParameter {
                name: "radius",
                value: radius.into_f64(),
                requirement: "finite and > 0",
            });
        }
        let distance = centre.length();
        if !(distance > radius) {
            return Err(EstimateError::InsideSphereLight {
                distance: distance.into_f64(),
                radius: radius.into_f64(),
            });
        }
        let ratio = radius / distance;
        Self::new(centre * (F::ONE / distance), ratio * ratio)?.with_radiance(radiance)
    }

    /// The same light with radiance `radiance`.
    ///
    /// # Errors
    /// [`EstimateError::InvalidRadiance`] unless it is finite and ≥ 0.
    pub fn with_radiance(mut self, radiance: F) -> Result<Self, EstimateError> {
        check_radiance(radiance)?;
        self.radiance = radiance;
        Ok(self)
    }

    /// The solid angle the light subtends, 2π(1 − cos α).
    pub fn solid_angle(&self) -> F {
        self.cone.solid_angle()
    }

    /// The cone-sampling density of `direction`: 1/solid angle inside the cone, 0 outside.
    #[inline]
    pub fn pdf(&self, direction: F::Vec3) -> F {
        self.cone.pdf(self.frame.to_local(direction))
    }
}

impl<F: Float> Light<F> for SphereLight<F> {
    #[inline]
    fn sample(&self, u: [F; 2]) -> Option<LightSample<F>> {
        mc_core::debug_assert_canonical!(u);
        let (local, pdf) = self.cone.sample_with_pdf(u);
        accept(self.frame.to_world(local), self.radiance, pdf)
    }

    #[inline]
    fn pdf(&self, direction: F::Vec3) -> F {
        SphereLight::pdf(self, direction)
    }

    #[inline]
    fn radiance(&self, direction: F::Vec3) -> F {
        if self.cone.contains(self.frame.to_local(direction)) {
            self.radiance
        } else {
            F::ZERO
        }
    }

    #[inline]
    fn invert(&self, direction: F::Vec3) -> Option<[F; 2]> {
        let local = self.frame.to_local(direction);
        self.cone.contains(local).then(|| self.cone.invert(local))
    }
}

/// A disk light of any orientation: `centre` (relative to the shading point), unit-or-not
/// `normal`, `radius`, emitting `radiance` from both faces.
///
/// **Sampling by area**: a uniform point of the disk by the concentric map
/// ([`ConcentricDisk`]), converted to solid angle, p_ω = d²/(πr² · |cos θ_light|) =
/// d³/(πr² h) with h the distance to the plane (not the cone of the disk: a disk seen off-axis
/// does not subtend a circular cone). **Hit test**: the ray meets the plane within the radius
/// (with a relative tolerance of 16ε, which every sample passes). **Inverse**: the hit point
/// through [`ConcentricDisk`]'s inverse.
///
/// ```
/// use mc_estimate::{DiskLight, Light};
/// use glam::DVec3;
/// // A disk of radius 1 facing the point from height 1, tilted by 30°.
/// let normal = DVec3::new(0.5, 0.0, 0.75f64.sqrt());
/// let disk = DiskLight::new(DVec3::new(0.2, 0.0, 1.0), normal, 1.0, 2.0f64)?;
/// let s = disk.sample([0.3, 0.9]).unwrap();
/// assert!((disk.pdf(s.direction) - s.pdf).abs() <= 1e-12 * s.pdf);
/// let u = disk.invert(s.direction).unwrap();
/// assert!((u[0] - 0.3).abs() <= 1e-9 && (u[1] - 0.9).abs() <= 1e-9);
/// assert_eq!(disk.radiance(-DVec3::Z), 0.0);
/// # Ok::<(), mc_estimate::EstimateError>(())
/// ```
#[derive(Clone, Copy, Debug)]
pub struct DiskLight<F: Float> {
    centre: F::Vec3,
    frame: Frame<F>,
    radius: F,
    /// centre·n̂, signed, nonzero.
    height: F,
    area_density: F,
    radiance: F,
}

impl<F: Float> DiskLight<F> {
    /// The disk around `centre` (relative to the shading point) with `normal` (any nonzero
    /// length) and `radius`.
    ///
    /// # Errors
    /// [`EstimateError::InvalidLightParameter`] for a non-finite centre or normal, a zero
    /// normal, or a radius that is not finite and > 0 or whose 1/(πr²) is not finite;
    /// [`EstimateError::PointOnLightPlane`] when the shading point is on the disk's plane;
    /// [`EstimateError::InvalidRadiance`].
    pub fn new(
        centre: F::Vec3,
        normal: F::Vec3,
        radius: F,
        radiance: F,
    ) -> Result<Self, EstimateError> {
        check_finite::<F>("centre", centre)?;
        check_finite::<F>("normal", normal)?;
        check_radiance(radiance)?;
        let length = normal.length();
        if !(length > F::ZERO && length.is_finite()) {
            return Err(EstimateError::InvalidLightParameter {
                name: "normal",
                value: length.into_f64(),
                requirement: "nonzero with a finite length; the value is its length",
            });
        }
        let area_density = F::ONE / (F::PI * radius * radius);
        if !(radius > F::ZERO && area_density.is_finite() && area_density > F::ZERO) {
            return Err(EstimateError::InvalidLightParameter {
                name: "radius",
                value: radius.into_f64(),
                requirement: "> 0 with a finite area density 1/(πr²)",
            });
        }
        let unit_normal = normal * (F::ONE / length);
        let height = centre.dot(unit_normal);
        if !(height != F::ZERO) {
            return Err(EstimateError::PointOnLightPlane {
                distance: height.into_f64(),
            });
        }
        Ok(Self {
            centre,
            frame: Frame::from_normal(unit_normal),
            radius,
            height,
            area_density,
            radiance,
        })
    }

    /// The area πr².
    pub fn area(&self) -> F {
        F::PI * self.radius * self.radius
    }

    /// The point of the unit disk where a direction meets the light (with the cosine between
    /// the direction and the normal, sign matching the plane's side), or `None` if it misses.
    #[inline]
    fn hit(&self, w: F::Vec3) -> Option<(F::Vec2, F)> {
        let cosine = w.dot(self.frame.normal);
        if !(cosine * self.height > F::ZERO) {
            return None;
        }
        let t = self.height / cosine;
        let offset = w * t - self.centre;
        let local = F::Vec2::new(
            offset.dot(self.frame.tangent) / self.radius,
            offset.dot(self.frame.bitangent) / self.radius,
        );
        let tolerance = F::ONE + F::from_f64(16.0) * F::epsilon() * (F::ONE + t / self.radius);
        let r2 = local.x() * local.x() + local.y() * local.y();
        (r2 <= tolerance * tolerance && local.x().is_finite() && local.y().is_finite())
            .then_some((local, cosine.abs()))
    }
}

impl<F: Float> Light<F> for DiskLight<F> {
    fn sample(&self, u: [F; 2]) -> Option<LightSample<F>> {
        mc_core::debug_assert_canonical!(u);
        let d = ConcentricDisk.sample(u);
        let x =
            self.centre + (self.frame.tangent * d.x() + self.frame.bitangent * d.y()) * self.radius;
        let distance = x.length();
        let pdf = area_sample_density(self.area_density, distance, self.height.abs());
        accept(x * (F::ONE / distance), self.radiance, pdf)
    }

    fn pdf(&self, direction: F::Vec3) -> F {
        match self.hit(direction) {
            Some((_, cosine)) => {
                area_direction_density(self.area_density, cosine, self.height.abs())
            }
            None => F::ZERO,
        }
    }

    fn radiance(&self, direction: F::Vec3) -> F {
        if self.hit(direction).is_some() {
            self.radiance
        } else {
            F::ZERO
        }
    }

    fn invert(&self, direction: F::Vec3) -> Option<[F; 2]> {
        let (local, _) = self.hit(direction)?;
        let r = (local.x() * local.x() + local.y() * local.y()).sqrt();
        let local = if r > F::ONE {
            F::Vec2::new(local.x() / r, local.y() / r)
        } else {
            local
        };
        Some(ConcentricDisk.invert(local))
    }
}

/// How a [`RectangleLight`] or [`TriangleLight`] draws its directions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PolygonSampling {
    /// A uniform point on the polygon, p_ω = d²/(A·|cos θ_light|): cheap, but noisy for a
    /// large polygon seen up close or at a grazing angle (the density varies as d³).
    Area,
    /// Uniform in the solid angle the polygon subtends, p_ω = 1/Ω
    /// ([`SphericalRectangle`], [`SphericalTriangle`]): every sample of a constant-radiance
    /// polygon has the same L/p, whatever its size or distance.
    SolidAngle,
}

/// A rectangle light: `corner` (relative to the shading point) plus [0, 1]·`edge_x` +
/// [0, 1]·`edge_y` (orthogonal edges), emitting `radiance` from both faces.
///
/// **Sampling** by [`PolygonSampling::Area`] (u ↦ corner + u₀e_x + u₁e_y, p_ω = d³/(A h),
/// h the distance to the plane) or [`PolygonSampling::SolidAngle`] ([`SphericalRectangle`],
/// p_ω = 1/Ω). **Hit test** (both modes): [`SphericalRectangle::contains`]. **Inverse**: the hit
/// point's coordinates along the edges (area), or [`SphericalRectangle`]'s inverse.
///
/// ```
/// use mc_estimate::{Light, PolygonSampling, RectangleLight};
/// use glam::DVec3;
/// let corner = DVec3::new(-0.5, -0.5, 1.0);
/// for sampling in [PolygonSampling::Area, PolygonSampling::SolidAngle] {
///     let light = RectangleLight::new(corner, DVec3::X, DVec3::Y, 1.0f64, sampling)?;
///     let s = light.sample([0.6, 0.1]).unwrap();
///     assert!((light.pdf(s.direction) - s.pdf).abs() <= 1e-12 * s.pdf);
///     let u = light.invert(s.direction).unwrap();
///     assert!((u[0] - 0.6).abs() <= 1e-9 && (u[1] - 0.1).abs() <= 1e-9);
/// }
/// # Ok::<(), mc_estimate::EstimateError>(())
/// ```
#[derive(Clone, Copy, Debug)]
pub struct RectangleLight<F: Float> {
    spherical: SphericalRectangle<F>,
    corner: F::Vec3,
    edge_x: F::Vec3,
    edge_y: F::Vec3,
    /// Unit normal pointing from the shading point toward the plane.
    normal: F::Vec3,
    /// Distance from the shading point to the plane, > 0.
    height: F,
    area_density: F,
    radiance: F,
    sampling: PolygonSampling,
}

impl<F: Float> RectangleLight<F> {
    /// The rectangle with `corner` and orthogonal `edge_x`, `edge_y`, all relative to the
    /// shading point.
    ///
    /// # Errors
    /// [`EstimateError::LightGeometry`] with [`SphericalRectangle::new`]'s error (non-finite or
    /// zero vectors, non-orthogonal edges, the shading point on the plane, a solid angle whose
    /// reciprocal overflows); [`EstimateError::InvalidLightParameter`] (`"area"`) when 1/A is
    /// not finite; [`EstimateError::InvalidRadiance`].
    pub fn new(
        corner: F::Vec3,
        edge_x: F::Vec3,
        edge_y: F::Vec3,
        radiance: F,
        sampling: PolygonSampling,
    ) -> Result<Self, EstimateError> {
        check_radiance(radiance)?;
        let spherical = SphericalRectangle::new(corner, edge_x, edge_y)
            .map_err(|error| EstimateError::LightGeometry { error })?;
        let normal = spherical.axes()[2];
        let height = corner.dot(normal);
        let area = edge_x.length() * edge_y.length();
        let area_density = F::ONE / area;
        if !(area_density.is_finite() && area_density > F::ZERO && height > F::ZERO) {
            return Err(EstimateError::InvalidLightParameter {
                name: "area",
                value: area.into_f64(),
                requirement: "> 0 with a finite density 1/A, and the shading point in front of the rectangle",
            });
        }
        Ok(Self {
            spherical,
            corner,
            edge_x,
            edge_y,
            normal,
            height,
            area_density,
            radiance,
            sampling,
        })
    }

    /// The solid angle Ω the rectangle subtends.
    pub fn solid_angle(&self) -> F {
        self.spherical.solid_angle()
    }

    /// The sampling mode.
    pub fn sampling(&self) -> PolygonSampling {
        self.sampling
    }
}

impl<F: Float> Light<F> for RectangleLight<F> {
    fn sample(&self, u: [F; 2]) -> Option<LightSample<F>> {
        mc_core::debug_assert_canonical!(u);
        match self.sampling {
            PolygonSampling::SolidAngle => {
                let (w, pdf) = self.spherical.sample_with_pdf(u);
                accept(w, self.radiance, pdf)
            }
            PolygonSampling::Area => {
                let x = self.corner + self.edge_x * u[0] + self.edge_y * u[1];
                let distance = x.length();
                let pdf = area_sample_density(self.area_density, distance, self.height);
                accept(x * (F::ONE / distance), self.radiance, pdf)
            }
        }
    }

    fn pdf(&self, direction: F::Vec3) -> F {
        if !self.spherical.contains(direction) {
            return F::ZERO;
        }
        match self.sampling {
            PolygonSampling::SolidAngle => self.spherical.density(),
            PolygonSampling::Area => {
                area_direction_density(self.area_density, direction.dot(self.normal), self.height)
            }
        }
    }

    fn radiance(&self, direction: F::Vec3) -> F {
        if self.spherical.contains(direction) {
            self.radiance
        } else {
            F::ZERO
        }
    }

    fn invert(&self, direction: F::Vec3) -> Option<[F; 2]> {
        if !self.spherical.contains(direction) {
            return None;
        }
        Some(match self.sampling {
            PolygonSampling::SolidAngle => self.spherical.invert(direction),
            PolygonSampling::Area => {
                let hit = direction * (self.height / direction.dot(self.normal));
                let offset = hit - self.corner;
                let clamp = |x: F| {
                    if x > F::ZERO {
                        x.clamp_below_one()
                    } else {
                        F::ZERO
                    }
                };
                [
                    clamp(offset.dot(self.edge_x) / self.edge_x.length_squared()),
                    clamp(offset.dot(self.edge_y) / self.edge_y.length_squared()),
                ]
            }
        })
    }
}

/// A triangle light with vertices p₀, p₁, p₂ (relative to the shading point), emitting
/// `radiance` from both faces.
///
/// **Sampling** by [`PolygonSampling::Area`] ([`TriangleSurface`], Heitz's map, p_ω = d³/(A h))
/// or [`PolygonSampling::SolidAngle`] ([`SphericalTriangle`], p_ω = 1/Ω). **Hit test** (both
/// modes): [`SphericalTriangle::contains`]. **Inverse**: [`TriangleSurface`]'s of the hit point,
/// or [`SphericalTriangle`]'s.
///
/// ```
/// use mc_estimate::{Light, PolygonSampling, TriangleLight};
/// use glam::DVec3;
/// let [a, b, c] = [DVec3::new(0.0, 0.0, 1.0), DVec3::new(1.0, 0.0, 1.0), DVec3::new(0.0, 1.0, 1.0)];
/// for sampling in [PolygonSampling::Area, PolygonSampling::SolidAngle] {
///     let light = TriangleLight::new(a, b, c, 1.0f64, sampling)?;
///     let s = light.sample([0.6, 0.1]).unwrap();
///     assert!((light.pdf(s.direction) - s.pdf).abs() <= 1e-12 * s.pdf);
///     let u = light.invert(s.direction).unwrap();
///     assert!((u[0] - 0.6).abs() <= 1e-9 && (u[1] - 0.1).abs() <= 1e-9);
///     assert_eq!(light.radiance(-DVec3::Z), 0.0);
/// }
/// # Ok::<(), mc_estimate::EstimateError>(())
/// ```
#[derive(Clone, Copy, Debug)]
pub struct TriangleLight<F: Float> {
    spherical: SphericalTriangle<F>,
    surface: TriangleSurface<F>,
    /// Unit normal pointing from the shading point toward the plane.
    normal: F::Vec3,
    /// Distance from the shading point to the plane, > 0.
    height: F,
    area_density: F,
    radiance: F,
    sampling: PolygonSampling,
}

impl<F: Float> TriangleLight<F> {
    /// The triangle (p₀, p₁, p₂), any winding, relative to the shading point.
    ///
    /// # Errors
    /// [`EstimateError::LightGeometry`] with [`SphericalTriangle::new`]'s or
    /// [`TriangleSurface::new`]'s error (non-finite vertices, a vertex at the shading point,
    /// collinear vertices, the shading point on the triangle's plane, a measure whose
    /// reciprocal overflows); [`EstimateError::PointOnLightPlane`] if the plane's distance
    /// still rounds to 0; [`EstimateError::InvalidRadiance`].
    pub fn new(
        p0: F::Vec3,
        p1: F::Vec3,
        p2: F::Vec3,
        radiance: F,
        sampling: PolygonSampling,
    ) -> Result<Self, EstimateError> {
        check_radiance(radiance)?;
        let geometry = |error| EstimateError::LightGeometry { error };
        let surface = TriangleSurface::new(p0, p1, p2).map_err(geometry)?;
        let spherical = SphericalTriangle::new(p0, p1, p2).map_err(geometry)?;
        let normal = surface.normal();
        let signed = p0.dot(normal);
        let (normal, height) = if signed < F::ZERO {
            (-normal, -signed)
        } else {
            (normal, signed)
        };
        if !(height > F::ZERO) {
            return Err(EstimateError::PointOnLightPlane {
                distance: signed.into_f64(),
            });
        }
        Ok(Self {
            spherical,
            surface,
            normal,
            height,
            area_density: F::ONE / surface.area(),
            radiance,
            sampling,
        })
    }

    /// The solid angle Ω the triangle subtends.
    pub fn solid_angle(&self) -> F {
        self.spherical.solid_angle()
    }

    /// The sampling mode.
    pub fn sampling(&self) -> PolygonSampling {
        self.sampling
    }
}

impl<F: Float> Light<F> for TriangleLight<F> {
    fn sample(&self, u: [F; 2]) -> Option<LightSample<F>> {
        mc_core::debug_assert_canonical!(u);
        match self.sampling {
            PolygonSampling::SolidAngle => {
                let (w, pdf) = self.spherical.sample_with_pdf(u);
                accept(w, self.radiance, pdf)
            }
            PolygonSampling::Area => {
                let x = self.surface.sample(u);
                let distance = x.length();
                let pdf = area_sample_density(self.area_density, distance, self.height);
                accept(x * (F::ONE / distance), self.radiance, pdf)
            }
        }
    }

    fn pdf(&self, direction: F::Vec3) -> F {
        if !self.spherical.contains(direction) {
            return F::ZERO;
        }
        match self.sampling {
            PolygonSampling::SolidAngle => self.spherical.density(),
            PolygonSampling::Area => {
                let cosine = direction.dot(self.normal);
                if cosine > F::ZERO {
                    area_direction_density(self.area_density, cosine, self.height)
                } else {
                    F::ZERO
                }
            }
        }
    }

    fn radiance(&self, direction: F::Vec3) -> F {
        if self.spherical.contains(direction) {
            self.radiance
        } else {
            F::ZERO
        }
    }

    fn invert(&self, direction: F::Vec3) -> Option<[F; 2]> {
        if !self.spherical.contains(direction) {
            return None;
        }
        match self.sampling {
            PolygonSampling::SolidAngle => Some(self.spherical.invert(direction)),
            PolygonSampling::Area => {
                let cosine = direction.dot(self.normal);
                (cosine > F::ZERO).then(|| self.surface.invert(direction * (self.height / cosine)))
            }
        }
    }
}

#[cfg(feature = "alloc")]
pub use environment::EnvironmentLight;

#[cfg(feature = "alloc")]
mod environment {
    use alloc::vec::Vec;

    use mc_core::{Float, Vector2, kernels};
    use mc_hemisphere::{LatLong, uv_to_solid_angle_pdf};
    use mc_inversion::{InversionError, PiecewiseConstant2D};

    use super::{Light, LightSample, accept, check_radiance};
    use crate::EstimateError;

    /// An environment light from a lat-long (equirectangular) image: `width × height` radiance
    /// values, row-major, row 0 at θ = 0 (the map's pole), column 0 at φ = 0 (its seam), pixel
    /// (i, j) covering u ∈ [i/width, (i+1)/width), v ∈ [j/height, (j+1)/height) with φ = 2πu,
    /// θ = πv ([`LatLong`]).
    ///
    /// **Sampling**: a [`PiecewiseConstant2D`] over (u, v) with pixel weights L_ij·sin θ_j,
    /// θ_j the row's central angle (sin θ_j is proportional to the pixel's solid angle
    /// 2π/width·(cos θ_j⁻ − cos θ_j⁺)), so pixels are drawn in proportion to the power they
    /// send; the density is returned per unit **solid angle**, p_ω = p_uv/(2π² sin θ) with the
    /// sin θ of the sampled direction.
    ///
    /// **The classic bug this avoids**: taking the table's p_uv (or a table built from the
    /// radiance alone) as if it were a solid-angle density. Without the 1/(2π² sin θ) Jacobian
    /// every estimate is biased, by a factor that depends on where the light is (a uniform
    /// environment comes out 2π²·⟨sin θ⟩ too bright, not π); with the Jacobian but without the
    /// sin θ weights the estimate is unbiased but the rows near the poles, tiny in solid angle,
    /// are drawn as often as the equator and their terms carry 1/sin θ, so the variance
    /// explodes. Here both are done once, in the constructor.
    ///
    /// The one direction without a finite density, the pole itself (sin θ = 0), is never
    /// returned: [`Light::sample`] gives `None` there (a set of measure zero) and
    /// [`Light::pdf`] gives 0.
    ///
    /// ```
    /// use mc_estimate::{EnvironmentLight, Light};
    /// use mc_hemisphere::LatLong;
    /// use glam::DVec3;
    /// // 4 × 2 pixels, z up: the upper hemisphere at radiance 1, the lower one black.
    /// let image = [1.0f64, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0];
    /// let sky = EnvironmentLight::new(&image, 4, 2, LatLong::<f64>::z_up())?;
    /// let s = sky.sample([0.3, 0.7]).unwrap();
    /// assert!(s.direction.z > 0.0 && s.radiance == 1.0);
    /// // p_uv = 2 on the upper half of the square, so p_ω = 2/(2π² sin θ).
    /// let sin_theta = s.direction.x.hypot(s.direction.y);
    /// let pi = core::f64::consts::PI;
    /// assert!((s.pdf - 1.0 / (pi * pi * sin_theta)).abs() <= 1e-12 * s.pdf);
    /// assert!((sky.pdf(s.direction) - s.pdf).abs() <= 1e-12 * s.pdf);
    /// assert_eq!(sky.radiance(-DVec3::Z), 0.0);
    /// # Ok::<(), mc_estimate::EstimateError>(())
    /// ```
    #[derive(Clone, Debug)]
    pub struct EnvironmentLight<F: Float> {
        table: PiecewiseConstant2D<F>,
        radiance: Vec<F>,
        width: usize,
        height: usize,
        map: LatLong<F>,
    }

    impl<F: Float> EnvironmentLight<F> {
        /// The light of the row-major `radiance` image (`width` columns along φ, `height` rows
        /// along θ) placed by `map` (its frame's normal is the image's pole θ = 0, its tangent
        /// the seam φ = 0, both in the shading frame).
        ///
        /// # Errors
        /// [`EstimateError::EnvironmentTable`] with [`InversionError::EmptyTable`] (a zero
        /// dimension), [`InversionError::SizeOverflow`], [`InversionError::LengthMismatch`],
        /// [`InversionError::AllZero`] (a black image) or
        /// [`InversionError::UnrepresentableBin`] (a lit pixel whose weight, relative to the
        /// brightest, rounds to 0 in `F`); [`EstimateError::InvalidRadiance`] for a negative,
        /// NaN or infinite pixel.
        pub fn new(
            radiance: &[F],
            width: usize,
            height: usize,
            map: LatLong<F>,
        ) -> Result<Self, EstimateError> {
            let table_error = |error| EstimateError::EnvironmentTable { error };
            if width == 0 || height == 0 {
                return Err(table_error(InversionError::EmptyTable));
            }
            let too_big = InversionError::SizeOverflow {
                requested: width as u128 * height as u128,
                limit: usize::MAX,
            };
            let expected = width.checked_mul(height).ok_or(table_error(too_big))?;
            if radiance.len() != expected {
                return Err(table_error(InversionError::LengthMismatch {
                    expected,
                    found: radiance.len(),
                }));
            }
            for &value in radiance {
                check_radiance(value)?;
            }
            // Weights in f64, scaled by the largest so that F holds them.
            let sin_theta =
                |row: usize| kernels::sin_cos_turns((row as f64 + 0.5) / (2.0 * height as f64)).0;
            let mut weights: Vec<f64> = Vec::with_capacity(expected);
            for (row, pixels) in radiance.chunks_exact(width).enumerate() {
                let s = sin_theta(row);
                weights.extend(pixels.iter().map(|value| value.into_f64() * s));
            }
            let largest = weights.iter().fold(0.0f64, |m, &w| m.max(w));
            if !(largest > 0.0) {
                return Err(table_error(InversionError::AllZero { entries: expected }));
            }
            let mut scaled = Vec::with_capacity(expected);
            for (index, &w) in weights.iter().enumerate() {
                let value = F::from_f64(w / largest);
                if w > 0.0 && !(value > F::ZERO) {
                    return Err(table_error(InversionError::UnrepresentableBin { index }));
                }
                scaled.push(value);
            }
            let table = PiecewiseConstant2D::new(&scaled, width, height, [F::ZERO; 2], [F::ONE; 2])
                .map_err(table_error)?;
            Ok(Self {
                table,
                radiance: radiance.to_vec(),
                width,
                height,
                map,
            })
        }

        /// The image's placement.
        pub fn orientation(&self) -> LatLong<F> {
            self.map
        }

        /// Re-aims the image for another shading frame (the table is kept).
        pub fn set_orientation(&mut self, map: LatLong<F>) {
            self.map = map;
        }

        /// The image's width and height in pixels.
        pub fn size(&self) -> (usize, usize) {
            (self.width, self.height)
        }

        /// The pixel radiance at (u, v), with the table's own binning.
        #[inline]
        fn pixel(&self, uv: [F; 2]) -> F {
            let bin = |x: F, n: usize| {
                let b = x.into_f64() * n as f64;
                if b >= 0.0 { (b as usize).min(n - 1) } else { 0 }
            };
            self.radiance[bin(uv[1], self.height) * self.width + bin(uv[0], self.width)]
        }
    }

    impl<F: Float> Light<F> for EnvironmentLight<F> {
        fn sample(&self, u: [F; 2]) -> Option<LightSample<F>> {
            mc_core::debug_assert_canonical!(u);
            let (point, pdf_uv) = self.table.sample_with_pdf(u);
            let uv = [point.x(), point.y()];
            let pdf = uv_to_solid_angle_pdf(pdf_uv, self.map.sin_theta(uv));
            accept(self.map.direction(uv), self.pixel(uv), pdf)
        }

        fn pdf(&self, direction: F::Vec3) -> F {
            let sin_theta = self.map.direction_sin_theta(direction);
            if !(sin_theta > F::ZERO) {
                return F::ZERO;
            }
            let uv = self.map.uv(direction);
            let pdf_uv = self.table.pdf(F::Vec2::new(uv[0], uv[1]));
            let pdf = uv_to_solid_angle_pdf(pdf_uv, sin_theta);
            if pdf.is_finite() { pdf } else { F::ZERO }
        }

        fn radiance(&self, direction: F::Vec3) -> F {
            self.pixel(self.map.uv(direction))
        }

        fn invert(&self, direction: F::Vec3) -> Option<[F; 2]> {
            let uv = self.map.uv(direction);
            Some(self.table.invert(F::Vec2::new(uv[0], uv[1])))
        }
    }
}

/// Debug builds assert that every light's `sample` gets a canonical uniform: a coordinate at
/// 1, NaN or negative panics, naming the light and the value (the area modes use `u` directly,
/// with no warp of their own to check it); `−0` and `1 − ε` pass.
#[cfg(all(test, debug_assertions))]
mod canonical_uniforms {
    use super::*;
    use mc_core::glam::DVec3;

    macro_rules! rejects {
        ($($name:ident: $call:expr;)*) => {$(
            #[test]
            #[should_panic(expected = "is outside [0, 1)")]
            fn $name() {
                let _ = $call;
            }
        )*};
    }

    fn rectangle(sampling: PolygonSampling) -> RectangleLight<f64> {
        let corner = DVec3::new(-0.5, -0.5, 1.0);
        RectangleLight::new(corner, DVec3::X, DVec3::Y, 1.0, sampling).unwrap()
    }

    fn triangle(sampling: PolygonSampling) -> TriangleLight<f64> {
        let (a, b, c) = (
            DVec3::new(0.0, 0.0, 1.0),
            DVec3::new(1.0, 0.0, 1.0),
            DVec3::new(0.0, 1.0, 1.0),
        );
        TriangleLight::new(a, b, c, 1.0, sampling).unwrap()
    }

    rejects! {
        sphere_at_one: SphereLight::<f64>::new(DVec3::Z, 0.01).unwrap().sample([1.0, 0.5]);
        disk_at_nan: DiskLight::new(DVec3::Z, DVec3::Z, 0.5, 1.0f64).unwrap().sample([0.5, f64::NAN]);
        rectangle_by_area_at_one: rectangle(PolygonSampling::Area).sample([1.0, 0.5]);
        rectangle_by_solid_angle_below_zero: rectangle(PolygonSampling::SolidAngle).sample([-0.5, 0.5]);
        triangle_by_area_at_nan: triangle(PolygonSampling::Area).sample([f64::NAN, 0.0]);
        strategy_at_one: crate::SamplingStrategy::<f64>::CosineHemisphere.sample([0.5, 1.0]);
    }

    #[test]
    fn negative_zero_and_the_largest_uniform_pass() {
        for u in [-0.0, f64::ONE_MINUS_EPSILON] {
            for v in [[u, 0.5], [0.5, u], [u, u]] {
                let _ = rectangle(PolygonSampling::Area).sample(v);
                let _ = triangle(PolygonSampling::SolidAngle).sample(v);
                let _ = SphereLight::<f64>::new(DVec3::Z, 0.01).unwrap().sample(v);
            }
        }
    }
}
