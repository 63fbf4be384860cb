//! The crate's one error type.

use core::fmt;

/// What a caller can get wrong when building a warp. Offending values are reported widened to
/// f64 (exact for both precisions).
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum WarpError {
    /// `cos θmax` was NaN or outside `[−1, 1]`.
    CosThetaMaxOutOfRange {
        /// The value given.
        cos_theta_max: f64,
    },
    /// The half-angle `θmax` was NaN or outside `[0, π]`.
    HalfAngleOutOfRange {
        /// The value given, in radians.
        theta_max: f64,
    },
    /// `sin²θmax` was NaN or outside `[0, 1]`.
    SinSquaredThetaMaxOutOfRange {
        /// The value given.
        sin_squared_theta_max: f64,
    },
    /// The cone has zero solid angle in this precision (1 − cos θmax is 0, or so small that
    /// the density 1/(2π(1 − cos θmax)) overflows): its distribution is a single direction,
    /// which should be handled as a delta, not sampled.
    EmptyCone {
        /// 1 − cos θmax as computed.
        one_minus_cos_theta_max: f64,
    },
    /// The cosine-power exponent was negative, NaN or infinite.
    InvalidExponent {
        /// The value given.
        exponent: f64,
    },
    /// A vertex, corner or edge vector had a NaN or infinite coordinate. Valid: finite.
    NonFiniteVector {
        /// Which input: the vertex index (0, 1, 2) of a triangle; for a rectangle 0 is the
        /// corner, 1 the first edge and 2 the second.
        index: usize,
        /// The vector given.
        vector: [f64; 3],
    },
    /// A spherical-triangle vertex or a rectangle edge was the zero vector (a vertex at the
    /// shading point has no direction). Valid: a nonzero length.
    ZeroVector {
        /// Which input, numbered as in [`WarpError::NonFiniteVector`].
        index: usize,
    },
    /// The triangle is degenerate in this precision: its vertices are collinear (or, for a
    /// spherical triangle, coplanar with the shading point), so the area or solid angle is 0,
    /// or it is so small that the density overflows. Valid: a measure whose reciprocal is a
    /// finite positive number.
    DegenerateTriangle {
        /// The area (planar triangle) or solid angle in steradians (spherical triangle) as
        /// computed.
        measure: f64,
    },
    /// The rectangle's two edge vectors are not orthogonal. Valid: |cos| ≤ 16ε between them.
    NonOrthogonalEdges {
        /// The cosine of the angle between the edges.
        cosine: f64,
    },
    /// The shading point lies on the plane of the rectangle (or so close that the distance
    /// rounds to 0), where the rectangle has no solid angle. Valid: a nonzero distance.
    PointOnPlane {
        /// The signed distance from the shading point to the plane, as computed.
        distance: f64,
    },
    /// The rectangle's solid angle is 0 in this precision, or so small that 1/Ω overflows.
    /// Valid: a solid angle whose reciprocal is a finite positive number.
    ZeroSolidAngle {
        /// The solid angle as computed, in steradians.
        solid_angle: f64,
    },
}

impl fmt::Display for WarpError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::CosThetaMaxOutOfRange { cos_theta_max } => {
                write!(f, "cos theta_max = {cos_theta_max} is not in [-1, 1]")
            }
            Self::HalfAngleOutOfRange { theta_max } => {
                write!(
                    f,
                    "cone half-angle theta_max = {theta_max} rad is not in [0, pi]"
                )
            }
            Self::SinSquaredThetaMaxOutOfRange {
                sin_squared_theta_max,
            } => write!(
                f,
                "sin^2 theta_max = {sin_squared_theta_max} is not in [0, 1]"
            ),
            Self::EmptyCone {
                one_minus_cos_theta_max,
            } => write!(
                f,
                "the cone is empty (1 - cos theta_max = {one_minus_cos_theta_max:e}): its density \
                 is a delta and cannot be sampled as a solid-angle density"
            ),
            Self::InvalidExponent { exponent } => write!(
                f,
                "cosine-power exponent {exponent} is not a finite number >= 0"
            ),
            Self::NonFiniteVector { index, vector } => write!(
                f,
                "input vector {index} = {vector:?} has a non-finite coordinate; it must be finite"
            ),
            Self::ZeroVector { index } => write!(
                f,
                "input vector {index} is zero; it must have a nonzero length"
            ),
            Self::DegenerateTriangle { measure } => write!(
                f,
                "the triangle is degenerate (area or solid angle {measure:e}): its vertices are \
                 collinear or its density 1/measure is not finite"
            ),
            Self::NonOrthogonalEdges { cosine } => write!(
                f,
                "the rectangle's edges are not orthogonal (cosine {cosine:e}); |cosine| must be \
                 at most 16 epsilon"
            ),
            Self::PointOnPlane { distance } => write!(
                f,
                "the shading point is on the rectangle's plane (distance {distance:e}); it must \
                 be off the plane"
            ),
            Self::ZeroSolidAngle { solid_angle } => write!(
                f,
                "the solid angle {solid_angle:e} sr is zero or too small for a finite density 1/solid_angle"
            ),
        }
    }
}

impl core::error::Error for WarpError {}
