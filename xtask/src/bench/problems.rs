//! The test problems of the study, each with its exact answer in closed form
//! (`../shared/REFERENCE.md`): the four Genz families at d = 2, 5, 10, a discontinuous 2D disk
//! indicator, and the two hemisphere scenes.

use statrs::function::erf::erf;

/// A Genz family on `[0, 1]^d` with difficulty `c` and shift `w`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Family {
    /// cos(2πw₁ + Σcᵢxᵢ).
    Oscillatory,
    /// Π 1/(cᵢ⁻² + (xᵢ − wᵢ)²).
    ProductPeak,
    /// exp(−Σcᵢ²(xᵢ − wᵢ)²).
    Gaussian,
    /// exp(−Σcᵢ|xᵢ − wᵢ|).
    Continuous,
}

impl Family {
    /// Every family, in report order.
    pub const ALL: [Family; 4] = [
        Family::Oscillatory,
        Family::ProductPeak,
        Family::Gaussian,
        Family::Continuous,
    ];

    /// The report name.
    pub fn name(self) -> &'static str {
        match self {
            Family::Oscillatory => "oscillatory",
            Family::ProductPeak => "product peak",
            Family::Gaussian => "Gaussian",
            Family::Continuous => "continuous",
        }
    }

    /// Σcᵢ, split evenly over the dimensions.
    fn total_difficulty(self) -> f64 {
        match self {
            Family::Oscillatory => 9.0,
            Family::ProductPeak => 7.25,
            Family::Gaussian => 7.03,
            Family::Continuous => 10.0,
        }
    }

    /// Smooth (analytic) integrands, on which Owen-scrambled Sobol reaches N^(−3/2).
    pub fn is_smooth(self) -> bool {
        !matches!(self, Family::Continuous)
    }

    /// Separable into positive 1D factors: these get a product importance sampler.
    pub fn is_separable(self) -> bool {
        !matches!(self, Family::Oscillatory)
    }
}

/// One Genz integrand: family, dimension and parameters.
#[derive(Clone, Debug)]
pub struct Genz {
    /// The family.
    pub family: Family,
    /// cᵢ = Σc / d.
    pub c: Vec<f64>,
    /// wᵢ = 0.1 + 0.8·frac(0.5 + i·(√5 − 1)/2), fixed and spread out.
    pub w: Vec<f64>,
}

impl Genz {
    /// The integrand of `family` in `dimensions` dimensions.
    pub fn new(family: Family, dimensions: usize) -> Self {
        let golden = (5f64.sqrt() - 1.0) / 2.0;
        let c = vec![family.total_difficulty() / dimensions as f64; dimensions];
        let w = (0..dimensions)
            .map(|i| 0.1 + 0.8 * (0.5 + i as f64 * golden).fract())
            .collect();
        Self { family, c, w }
    }

    /// The dimension d.
    pub fn dimensions(&self) -> usize {
        self.c.len()
    }

    /// f(x).
    #[inline]
    pub fn eval(&self, x: &[f64]) -> f64 {
        let pairs = x.iter().zip(self.c.iter().zip(&self.w));
        match self.family {
            Family::Oscillatory => {
                let phase: f64 = x.iter().zip(&self.c).map(|(x, c)| c * x).sum();
                (2.0 * core::f64::consts::PI * self.w[0] + phase).cos()
            }
            Family::ProductPeak => pairs
                .map(|(x, (c, w))| 1.0 / (1.0 / (c * c) + (x - w) * (x - w)))
                .product(),
            Family::Gaussian => {
                let s: f64 = pairs.map(|(x, (c, w))| c * c * (x - w) * (x - w)).sum();
                (-s).exp()
            }
            Family::Continuous => {
                let s: f64 = pairs.map(|(x, (c, w))| c * (x - w).abs()).sum();
                (-s).exp()
            }
        }
    }

    /// The 1D factor of dimension `i` (separable families only).
    pub fn factor(&self, i: usize, x: f64) -> f64 {
        let (c, w) = (self.c[i], self.w[i]);
        match self.family {
            Family::Oscillatory => 1.0,
            Family::ProductPeak => 1.0 / (1.0 / (c * c) + (x - w) * (x - w)),
            Family::Gaussian => (-(c * c) * (x - w) * (x - w)).exp(),
            Family::Continuous => (-c * (x - w).abs()).exp(),
        }
    }

    /// The closed-form integral over `[0, 1]^d` (REFERENCE.md).
    pub fn exact(&self) -> f64 {
        let pairs = self.c.iter().zip(&self.w);
        match self.family {
            Family::Oscillatory => {
                let half: f64 = 0.5 * self.c.iter().sum::<f64>();
                let product: f64 = self.c.iter().map(|c| 2.0 * (c / 2.0).sin() / c).product();
                (2.0 * core::f64::consts::PI * self.w[0] + half).cos() * product
            }
            Family::ProductPeak => pairs
                .map(|(c, w)| c * ((c * (1.0 - w)).atan() + (c * w).atan()))
                .product(),
            Family::Gaussian => pairs
                .map(|(c, w)| {
                    core::f64::consts::PI.sqrt() / (2.0 * c) * (erf(c * (1.0 - w)) + erf(c * w))
                })
                .product(),
            Family::Continuous => pairs
                .map(|(c, w)| (2.0 - (-c * w).exp() - (-c * (1.0 - w)).exp()) / c)
                .product(),
        }
    }
}

/// The disk of radius 0.4 centred in the unit square: f = 1 inside, 0 outside.
pub const DISK_RADIUS_SQUARED: f64 = 0.16;

/// The disk indicator.
#[inline]
pub fn disk(x: &[f64; 2]) -> f64 {
    let (dx, dy) = (x[0] - 0.5, x[1] - 0.5);
    if dx * dx + dy * dy < DISK_RADIUS_SQUARED {
        1.0
    } else {
        0.0
    }
}

/// ∫ disk = π r².
pub fn disk_exact() -> f64 {
    core::f64::consts::PI * DISK_RADIUS_SQUARED
}

/// The hemisphere scenes of REFERENCE.md.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scene {
    /// Uniform environment of radiance 1: E = π.
    UniformEnvironment,
    /// A sphere light of radiance 1 and angular radius 30° on the normal: E = π/4.
    SphereLight30,
}

impl Scene {
    /// The report name.
    pub fn name(self) -> &'static str {
        match self {
            Scene::UniformEnvironment => "uniform environment",
            Scene::SphereLight30 => "sphere light 30°",
        }
    }

    /// E.
    pub fn exact(self) -> f64 {
        match self {
            Scene::UniformEnvironment => core::f64::consts::PI,
            Scene::SphereLight30 => core::f64::consts::FRAC_PI_4,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A midpoint-rule check of every closed form at d = 2 (the integrands are smooth enough
    /// for 1000² cells to agree to 1e-4 relative, the continuous one's kink included).
    #[test]
    fn closed_forms_match_quadrature_in_two_dimensions() {
        let cells = 1000;
        for family in Family::ALL {
            let genz = Genz::new(family, 2);
            let h = 1.0 / cells as f64;
            let mut sum = 0.0;
            for i in 0..cells {
                for j in 0..cells {
                    sum += genz.eval(&[(i as f64 + 0.5) * h, (j as f64 + 0.5) * h]);
                }
            }
            let quadrature = sum * h * h;
            let exact = genz.exact();
            let error = ((quadrature - exact) / exact).abs();
            assert!(error <= 1e-4, "{}: {quadrature} vs {exact}", family.name());
        }
    }

    #[test]
    fn separable_factors_multiply_to_the_integrand() {
        for family in [Family::ProductPeak, Family::Gaussian, Family::Continuous] {
            let genz = Genz::new(family, 5);
            let x = [0.1, 0.3, 0.5, 0.7, 0.9];
            let product: f64 = (0..5).map(|i| genz.factor(i, x[i])).product();
            let error = ((product - genz.eval(&x)) / genz.eval(&x)).abs();
            assert!(error <= 1e-12);
        }
    }
}
