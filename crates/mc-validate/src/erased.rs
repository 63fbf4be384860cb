//! Samplers erased behind one shape, so that one harness (and `cargo xtask sample`) can hold any
//! of them: [`Point`] for what they draw, [`ErasedSampler`] for the map and its pdf.

use mc_core::{Float, Sampler, Vector2, Vector3};

/// A sample, whatever the sampler draws.
#[derive(Clone, Debug, PartialEq)]
pub enum Point<F> {
    /// A real number (1D samplers).
    Scalar(F),
    /// An index (discrete samplers).
    Index(usize),
    /// A point of the plane (2D tables, disks).
    Planar(F, F),
    /// A direction.
    Direction(F, F, F),
    /// A point of the unit cube `[0, 1)^d` (uniform and QMC point sets).
    Many(Vec<F>),
}

/// A sampler seen through canonical uniforms given as a slice and points as [`Point`]s.
pub trait ErasedSampler<F: Float> {
    /// Number of canonical uniforms per sample.
    fn uniforms(&self) -> usize;
    /// Maps `u` (of length [`ErasedSampler::uniforms`]) to a sample.
    fn sample(&self, u: &[F]) -> Point<F>;
    /// The sampler's own pdf (or pmf) at `x`; 0 for a point of the wrong shape.
    fn pdf(&self, x: Point<F>) -> F;
}

type SampleFn<F> = Box<dyn Fn(&[F]) -> Point<F> + Send + Sync>;
type PdfFn<F> = Box<dyn Fn(Point<F>) -> F + Send + Sync>;

/// A sampler behind closures: how many uniforms it takes, the map, and its pdf.
pub struct DynSampler<F> {
    /// Number of canonical uniforms per sample.
    pub uniforms: usize,
    sample: SampleFn<F>,
    pdf: PdfFn<F>,
}

impl<F: Float> ErasedSampler<F> for DynSampler<F> {
    fn uniforms(&self) -> usize {
        self.uniforms
    }
    fn sample(&self, u: &[F]) -> Point<F> {
        (self.sample)(u)
    }
    fn pdf(&self, x: Point<F>) -> F {
        (self.pdf)(x)
    }
}

impl<F: Float> DynSampler<F> {
    /// From closures.
    pub fn new(
        uniforms: usize,
        sample: impl Fn(&[F]) -> Point<F> + Send + Sync + 'static,
        pdf: impl Fn(Point<F>) -> F + Send + Sync + 'static,
    ) -> Self {
        DynSampler {
            uniforms,
            sample: Box::new(sample),
            pdf: Box::new(pdf),
        }
    }

    /// Maps `u` (of length [`DynSampler::uniforms`]) to a sample.
    pub fn sample(&self, u: &[F]) -> Point<F> {
        (self.sample)(u)
    }

    /// The sampler's own pdf (or pmf) at `x`; 0 for a point of the wrong shape.
    pub fn pdf(&self, x: Point<F>) -> F {
        (self.pdf)(x)
    }

    /// A 1D sampler, `Uniform = F`, `Point = F`.
    pub fn scalar<S>(s: S) -> Self
    where
        S: Sampler<F, Uniform = F, Point = F> + Send + Sync + 'static,
        F: 'static,
    {
        let s = std::sync::Arc::new(s);
        let t = s.clone();
        DynSampler::new(
            1,
            move |u| Point::Scalar(s.sample(u[0])),
            move |x| match x {
                Point::Scalar(x) => t.pdf(x),
                _ => F::ZERO,
            },
        )
    }

    /// A discrete sampler, `Uniform = F`, `Point = usize`.
    pub fn index<S>(s: S) -> Self
    where
        S: Sampler<F, Uniform = F, Point = usize> + Send + Sync + 'static,
        F: 'static,
    {
        let s = std::sync::Arc::new(s);
        let t = s.clone();
        DynSampler::new(
            1,
            move |u| Point::Index(s.sample(u[0])),
            move |x| match x {
                Point::Index(i) => t.pdf(i),
                _ => F::ZERO,
            },
        )
    }

    /// A planar sampler, `Uniform = [F; 2]`, `Point = F::Vec2`.
    pub fn planar<S>(s: S) -> Self
    where
        S: Sampler<F, Uniform = [F; 2], Point = F::Vec2> + Send + Sync + 'static,
        F: 'static,
    {
        let s = std::sync::Arc::new(s);
        let t = s.clone();
        DynSampler::new(
            2,
            move |u| {
                let p = s.sample([u[0], u[1]]);
                Point::Planar(p.x(), p.y())
            },
            move |x| match x {
                Point::Planar(a, b) => t.pdf(F::Vec2::new(a, b)),
                _ => F::ZERO,
            },
        )
    }

    /// A direction sampler, `Uniform = [F; 2]`, `Point = F::Vec3`.
    pub fn direction<S>(s: S) -> Self
    where
        S: Sampler<F, Uniform = [F; 2], Point = F::Vec3> + Send + Sync + 'static,
        F: 'static,
    {
        let s = std::sync::Arc::new(s);
        let t = s.clone();
        DynSampler::new(
            2,
            move |u| {
                let p = s.sample([u[0], u[1]]);
                Point::Direction(p.x(), p.y(), p.z())
            },
            move |x| match x {
                Point::Direction(a, b, c) => t.pdf(F::Vec3::new(a, b, c)),
                _ => F::ZERO,
            },
        )
    }
}
