//! Lights and MIS: exact irradiance (uniform environment πL, Lambert's polygon formula with the
//! polygon clipped to the upper hemisphere, a disk on its axis πr²/(h² + r²), an environment
//! map integrated pixel by pixel), every strategy unbiased within 5σ̂, MIS no worse than the
//! worse of its parts, pdf(sample) consistency, sample → invert round trips, misses at radiance
//! 0 and pdf 0, the edge uniforms, and the constructors' errors. f32 and f64, fixed seeds.
//!
//! False alarms: each 5σ̂ check fails by chance with probability ≈ 6·10⁻⁷ (normal tails; the
//! terms are bounded or light-tailed here); about 300 such checks run, so ≈ 2·10⁻⁴ in all, and
//! the seeds are fixed, so a pass is reproducible.
//!
//! (Over 600 lines: one exact-irradiance fixture shared by every light and MIS combination, each
//! test short.)

// The reference values are quoted to 17 digits, as REFERENCE.md gives them.
#![allow(clippy::excessive_precision)]

use glam::DVec3;
use mc_core::{Float, Vector3};
use mc_estimate::*;
use mc_hemisphere::LatLong;
use mc_rng::Pcg32;

const PI: f64 = core::f64::consts::PI;
const N: u64 = 8_000;

fn v<F: Float>(p: DVec3) -> F::Vec3 {
    F::Vec3::new(F::from_f64(p.x), F::from_f64(p.y), F::from_f64(p.z))
}

fn within_5_sigma(estimate: &Estimate, truth: f64, slack: f64) -> bool {
    (estimate.value - truth).abs() <= 5.0 * estimate.standard_error() + slack
}

fn term_variance(estimate: &Estimate) -> f64 {
    estimate.variance_of_mean * estimate.samples as f64
}

/// The polygon clipped to z ≥ 0 (Sutherland–Hodgman against one plane).
fn clip_to_upper_hemisphere(polygon: &[DVec3]) -> Vec<DVec3> {
    let mut out = Vec::new();
    for (i, &a) in polygon.iter().enumerate() {
        let b = polygon[(i + 1) % polygon.len()];
        if a.z >= 0.0 {
            out.push(a);
        }
        if (a.z >= 0.0) != (b.z >= 0.0) {
            let t = a.z / (a.z - b.z);
            let mut p = a + (b - a) * t;
            p.z = 0.0;
            out.push(p);
        }
    }
    out
}

/// Lambert's formula E = L/2·|Σᵢ θᵢ (n·γᵢ)|, n = +z, after clipping to the upper hemisphere.
fn lambert(polygon: &[DVec3], radiance: f64) -> f64 {
    let clipped = clip_to_upper_hemisphere(polygon);
    if clipped.len() < 3 {
        return 0.0;
    }
    let mut sum = 0.0;
    for (i, &a) in clipped.iter().enumerate() {
        let b = clipped[(i + 1) % clipped.len()];
        let cross = a.cross(b);
        let length = cross.length();
        if length == 0.0 {
            continue;
        }
        let theta = length.atan2(a.dot(b));
        sum += theta * cross.z / length;
    }
    0.5 * radiance * sum.abs()
}

#[test]
fn lambert_helper_reproduces_the_reference_values() {
    let square = [
        DVec3::new(-0.5, -0.5, 1.0),
        DVec3::new(0.5, -0.5, 1.0),
        DVec3::new(0.5, 0.5, 1.0),
        DVec3::new(-0.5, 0.5, 1.0),
    ];
    assert!((lambert(&square, 1.0) - 0.752_274_688_454_107_48).abs() <= 1e-15);
    let triangle = [
        DVec3::Z,
        DVec3::new(1.0, 0.0, 1.0),
        DVec3::new(0.0, 1.0, 1.0),
    ];
    assert!((lambert(&triangle, 1.0) - 0.302_299_894_039_036_31).abs() <= 1e-15);
    // Clipping: a square straddling the horizon sees only its upper half.
    let straddling = square.map(|p| p - DVec3::new(0.0, 0.0, 1.0) + DVec3::new(0.0, 2.0, 0.0));
    let upper = lambert(&straddling, 1.0);
    assert!(upper > 0.0 && upper < lambert(&square, 1.0));
}

/// A random unit vector from the generator.
fn random_unit(rng: &mut Pcg32) -> DVec3 {
    loop {
        let p = DVec3::new(
            2.0 * rng.uniform::<f64>() - 1.0,
            2.0 * rng.uniform::<f64>() - 1.0,
            2.0 * rng.uniform::<f64>() - 1.0,
        );
        let l = p.length();
        if l > 0.1 && l <= 1.0 {
            return p / l;
        }
    }
}

/// Polygons for the exact tests: the two reference ones, then random ones (some partly or
/// wholly below the horizon), as (corner, edge_x, edge_y) rectangles and triangles.
fn rectangles() -> Vec<[DVec3; 3]> {
    let mut list = vec![
        [DVec3::new(-0.5, -0.5, 1.0), DVec3::X, DVec3::Y],
        // Vertical, half below the horizon.
        [DVec3::new(-0.5, 0.8, -0.5), DVec3::X, DVec3::Z],
        // Wholly below: E = 0 exactly.
        [DVec3::new(-0.5, -0.5, -1.0), DVec3::X, DVec3::Y],
        // Tiny: Ω ≈ 10⁻¹⁰ sr. Its MIS estimates come out 3·10⁻¹¹ low (relative) but within the
        // absolute slack: the light samples carry the weight 1 − p_cos/p_light, and the cosine
        // samples that would make up the rest hit it with probability ~10⁻¹¹.
        [
            DVec3::new(-0.5e-5, -0.5e-5, 1.0),
            DVec3::X * 1e-5,
            DVec3::Y * 1e-5,
        ],
    ];
    let mut rng = Pcg32::new(2026, 14);
    while list.len() < 10 {
        let a = random_unit(&mut rng);
        let b = random_unit(&mut rng);
        let b = (b - a * a.dot(b)).normalize();
        let corner = DVec3::new(
            2.0 * rng.uniform::<f64>() - 1.0,
            2.0 * rng.uniform::<f64>() - 1.0,
            2.0 * rng.uniform::<f64>() - 0.5,
        );
        let (wx, wy) = (
            0.3 + 1.2 * rng.uniform::<f64>(),
            0.3 + 1.2 * rng.uniform::<f64>(),
        );
        let normal = a.cross(b);
        if corner.dot(normal).abs() > 0.2 {
            list.push([corner, a * wx, b * wy]);
        }
    }
    list
}

fn triangles() -> Vec<[DVec3; 3]> {
    let mut list = vec![
        [
            DVec3::Z,
            DVec3::new(1.0, 0.0, 1.0),
            DVec3::new(0.0, 1.0, 1.0),
        ],
        // Straddling the horizon.
        [
            DVec3::new(0.5, -0.5, -0.3),
            DVec3::new(0.5, 0.5, -0.3),
            DVec3::new(0.3, 0.0, 0.6),
        ],
        // pbrt-v4 #211: a triangle covering nearly the whole hemisphere.
        [
            DVec3::new(-200.0, -200.0, 1.0),
            DVec3::new(200.0, -200.0, 1.0),
            DVec3::new(0.0, 300.0, 1.0),
        ],
    ];
    let mut rng = Pcg32::new(2026, 41);
    while list.len() < 9 {
        let p: [DVec3; 3] = core::array::from_fn(|_| {
            DVec3::new(
                2.0 * rng.uniform::<f64>() - 1.0,
                2.0 * rng.uniform::<f64>() - 1.0,
                2.0 * rng.uniform::<f64>() - 0.5,
            )
        });
        let normal = (p[1] - p[0]).cross(p[2] - p[0]);
        if normal.length() > 0.2 && p[0].dot(normal.normalize()).abs() > 0.2 {
            list.push(p);
        }
    }
    list
}

/// Light sampling, cosine sampling and light + cosine MIS (both heuristics) of the light's own
/// radiance, each within 5σ̂ of `exact`; MIS per-term variance no worse than 1.25× the worse
/// of light and cosine sampling. Returns the largest |error| seen.
fn check_strategies<F: Float, Li: Light<F>>(light: &Li, exact: f64, seed: u64, label: &str) -> f64 {
    let radiance = |w: F::Vec3| light.radiance(w);
    // f32: the directions and densities carry a relative rounding of ~10⁻⁶.
    let slack = if F::MANTISSA_DIGITS < 30 {
        1e-5 * exact.max(1e-3)
    } else {
        1e-12
    };
    let light_only =
        DirectLighting::light_sampling(light, radiance).estimate(&mut Pcg32::new(seed, 1), N);
    let cosine_only = DirectLighting::new(LightingStrategy::CosineHemisphere, radiance)
        .estimate(&mut Pcg32::new(seed, 2), N);
    let mut worst: f64 = 0.0;
    let mut z: f64 = 0.0;
    // A light of 10⁻¹⁰ sr is (almost surely) never hit by 8000 cosine samples: their estimate
    // is 0, correctly, but not within 5σ̂ = 0 of E; only the light sampling is checked then.
    let checked: &[(&str, &Estimate)] = if cosine_only.value == 0.0 && exact > 0.0 && exact < 1e-6 {
        &[("light", &light_only)]
    } else {
        &[("light", &light_only), ("cosine", &cosine_only)]
    };
    for &(name, e) in checked {
        assert!(
            within_5_sigma(e, exact, slack),
            "{label} {} {name}: {e:?} vs {exact}",
            F::NAME
        );
        assert_eq!(e.non_finite, 0);
        worst = worst.max((e.value - exact).abs());
        if e.standard_error() > 0.0 {
            z = z.max(e.z_score(exact).abs());
        }
    }
    let bound = 1.25 * term_variance(&light_only).max(term_variance(&cosine_only)) + 1e-12;
    for heuristic in [MisHeuristic::Balance, MisHeuristic::Power] {
        let mis = DirectLighting::light_and_cosine(light, heuristic, radiance)
            .estimate(&mut Pcg32::new(seed, 3), N);
        assert!(
            within_5_sigma(&mis, exact, slack),
            "{label} {} MIS {heuristic:?}: {mis:?} vs {exact}",
            F::NAME
        );
        assert!(
            term_variance(&mis) <= bound,
            "{label} {} MIS {heuristic:?} variance {} > {bound}",
            F::NAME,
            term_variance(&mis)
        );
        worst = worst.max((mis.value - exact).abs());
        if mis.standard_error() > 0.0 {
            z = z.max(mis.z_score(exact).abs());
        }
    }
    println!(
        "{label} {}: exact {exact:.6e}, largest |error| {worst:.2e} (relative {:.1e}), largest |z| {z:.2}",
        F::NAME,
        worst / exact.max(f64::MIN_POSITIVE)
    );
    worst
}

/// pdf(sample) against the sample's density, radiance along it, invert round trip, finite
/// outputs at the edge uniforms, and misses at 0.
fn check_consistency<F: Float, Li: Light<F>>(
    light: &Li,
    miss: Option<DVec3>,
    invert_tolerance: f64,
    label: &str,
) {
    let relative = if F::MANTISSA_DIGITS < 30 { 2e-4 } else { 1e-9 };
    let mut rng = Pcg32::new(99, 7);
    let edge = [F::ZERO, F::HALF, F::ONE_MINUS_EPSILON];
    let mut uniforms: Vec<[F; 2]> = (0..300)
        .map(|_| {
            [
                F::from_f64(rng.uniform::<f64>()),
                F::from_f64(rng.uniform::<f64>()),
            ]
        })
        .collect();
    for a in edge {
        for b in edge {
            uniforms.push([a, b]);
        }
    }
    for (k, u) in uniforms.iter().enumerate() {
        let Some(s) = light.sample(*u) else {
            continue;
        };
        let d = s.direction;
        assert!(
            d.x().is_finite() && d.y().is_finite() && d.z().is_finite(),
            "{label}"
        );
        assert!((d.length().into_f64() - 1.0).abs() <= 1e-5, "{label}");
        assert!(s.pdf > F::ZERO && s.pdf.is_finite(), "{label}");
        let pdf = light.pdf(d);
        assert!(
            (pdf.into_f64() - s.pdf.into_f64()).abs() <= relative * s.pdf.into_f64(),
            "{label} {} pdf {pdf} vs {}",
            F::NAME,
            s.pdf
        );
        assert_eq!(light.radiance(d), s.radiance, "{label}");
        // Round trips away from the edges (the edge uniforms only need finite outputs).
        if k < 300 {
            let back = light.invert(d).expect("a sampled direction hits");
            let error = (back[0].into_f64() - u[0].into_f64())
                .abs()
                .max((back[1].into_f64() - u[1].into_f64()).abs());
            assert!(
                error <= invert_tolerance,
                "{label} {} invert {u:?} -> {back:?}",
                F::NAME
            );
        }
    }
    let Some(miss) = miss else {
        return;
    };
    let miss = v::<F>(miss);
    assert_eq!(light.radiance(miss), F::ZERO, "{label}");
    assert_eq!(light.pdf(miss), F::ZERO, "{label}");
    assert!(light.invert(miss).is_none(), "{label}");
}

fn polygons<F: Float>() {
    let f32_like = F::MANTISSA_DIGITS < 30;
    let invert_tolerance = if f32_like { 2e-2 } else { 1e-6 };
    let mut worst: f64 = 0.0;
    for (k, [corner, ex, ey]) in rectangles().into_iter().enumerate() {
        let exact = lambert(&[corner, corner + ex, corner + ex + ey, corner + ey], 1.5);
        for sampling in [PolygonSampling::Area, PolygonSampling::SolidAngle] {
            let light = RectangleLight::new(
                v::<F>(corner),
                v::<F>(ex),
                v::<F>(ey),
                F::from_f64(1.5),
                sampling,
            )
            .unwrap();
            let label = format!("rectangle {k} {sampling:?}");
            worst = worst.max(check_strategies(&light, exact, 10 + k as u64, &label));
            let miss = -(corner + 0.5 * (ex + ey)).normalize();
            check_consistency(&light, Some(miss), invert_tolerance, &label);
            // The density integrates to 1: E[1/p] over light samples is the solid angle.
            let mut sum = 0.0;
            let mut sum2 = 0.0;
            let mut rng = Pcg32::new(5, k as u64);
            for _ in 0..2000 {
                let u = [
                    F::from_f64(rng.uniform::<f64>()),
                    F::from_f64(rng.uniform::<f64>()),
                ];
                let x = light.sample(u).map_or(0.0, |s| 1.0 / s.pdf.into_f64());
                sum += x;
                sum2 += x * x;
            }
            let mean = sum / 2000.0;
            let se = ((sum2 / 2000.0 - mean * mean).max(0.0) / 2000.0).sqrt();
            let omega = light.solid_angle().into_f64();
            assert!(
                (mean - omega).abs() <= 5.0 * se + 1e-5 * omega,
                "{label} Ω {mean} vs {omega}"
            );
        }
    }
    for (k, p) in triangles().into_iter().enumerate() {
        let exact = lambert(&p, 0.75);
        for sampling in [PolygonSampling::Area, PolygonSampling::SolidAngle] {
            let light = TriangleLight::new(
                v::<F>(p[0]),
                v::<F>(p[1]),
                v::<F>(p[2]),
                F::from_f64(0.75),
                sampling,
            )
            .unwrap();
            let label = format!("triangle {k} {sampling:?}");
            worst = worst.max(check_strategies(&light, exact, 30 + k as u64, &label));
            let miss = -((p[0] + p[1] + p[2]) / 3.0).normalize();
            check_consistency(&light, Some(miss), invert_tolerance, &label);
        }
    }
    println!(
        "{}: largest |error| over the polygon estimates {worst:.3e}",
        F::NAME
    );
}

#[test]
fn polygons_match_lambert_f32() {
    polygons::<f32>();
}

#[test]
fn polygons_match_lambert_f64() {
    polygons::<f64>();
}

fn disks<F: Float>() {
    let invert_tolerance = if F::MANTISSA_DIGITS < 30 { 1e-2 } else { 1e-7 };
    // On the axis: E = πL r²/(h² + r²), whichever way the normal faces.
    for (h, r, flip) in [(1.0, 1.0, false), (2.0, 0.5, true), (0.3, 2.0, false)] {
        let normal = if flip { DVec3::Z } else { -DVec3::Z };
        let light = DiskLight::new(
            v::<F>(DVec3::new(0.0, 0.0, h)),
            v::<F>(normal),
            F::from_f64(r),
            F::from_f64(2.0),
        )
        .unwrap();
        let exact = 2.0 * PI * r * r / (h * h + r * r);
        let label = format!("disk h {h} r {r}");
        check_strategies(&light, exact, 50, &label);
        check_consistency(&light, Some(-DVec3::Z), invert_tolerance, &label);
        // The reference value itself, to the f64 rounding of the formula.
        assert!((light.area().into_f64() - PI * r * r).abs() <= 1e-6 * PI * r * r);
    }
    // Off axis and tilted, partly below the horizon: light and cosine sampling agree.
    let light = DiskLight::new(
        v::<F>(DVec3::new(1.0, 0.5, 0.2)),
        v::<F>(DVec3::new(-1.0, 0.2, 0.4)),
        F::from_f64(0.8),
        F::ONE,
    )
    .unwrap();
    let radiance = |w: F::Vec3| light.radiance(w);
    let a = DirectLighting::light_sampling(&light, radiance).estimate(&mut Pcg32::new(1, 1), 4 * N);
    let b = DirectLighting::new(LightingStrategy::CosineHemisphere, radiance)
        .estimate(&mut Pcg32::new(1, 2), 4 * N);
    let sigma = (a.variance_of_mean + b.variance_of_mean).sqrt();
    assert!(
        (a.value - b.value).abs() <= 5.0 * sigma,
        "tilted disk {a:?} {b:?}"
    );
    check_consistency(&light, Some(-DVec3::X), invert_tolerance, "tilted disk");
}

#[test]
fn disks_f32() {
    disks::<f32>();
}

#[test]
fn disks_f64() {
    disks::<f64>();
}

fn spheres<F: Float>() {
    // E = πL sin²α cos θ_c for a sphere wholly above the horizon.
    let centre = DVec3::new(0.6, -0.3, 1.5);
    let (r, radiance) = (0.5, 3.0);
    let light =
        SphereLight::from_sphere(v::<F>(centre), F::from_f64(r), F::from_f64(radiance)).unwrap();
    let d = centre.length();
    let exact = PI * radiance * (r / d) * (r / d) * centre.z / d;
    check_strategies(&light, exact, 60, "sphere");
    check_consistency(
        &light,
        Some(-centre.normalize()),
        if F::MANTISSA_DIGITS < 30 { 1e-2 } else { 1e-7 },
        "sphere",
    );
    // The old constructor still gives radiance 1.
    let old = SphereLight::new(v::<F>(DVec3::Z), F::from_f64(0.25)).unwrap();
    assert_eq!(old.radiance(v::<F>(DVec3::Z)), F::ONE);
}

#[test]
fn spheres_f32() {
    spheres::<f32>();
}

#[test]
fn spheres_f64() {
    spheres::<f64>();
}

/// ∫ cos θ dω over pixel rows of a z-up lat-long map, clipped to θ ≤ π/2: for a pixel
/// [φ₀, φ₁] × [θ₀, θ₁], Δφ·(sin²θ₁ − sin²θ₀)/2.
fn exact_environment_irradiance(image: &[f64], width: usize, height: usize) -> f64 {
    let mut total = 0.0;
    for j in 0..height {
        let theta0 = PI * j as f64 / height as f64;
        let theta1 = (PI * (j + 1) as f64 / height as f64).min(PI / 2.0);
        if theta0 >= PI / 2.0 {
            break;
        }
        let row = 0.5 * (theta1.sin().powi(2) - theta0.sin().powi(2)) * 2.0 * PI / width as f64;
        total += row * image[j * width..(j + 1) * width].iter().sum::<f64>();
    }
    total
}

fn environments<F: Float>() {
    // Uniform: πL, and every light sample below the horizon gives 0.
    let (width, height) = (16, 8);
    let uniform = vec![F::from_f64(2.0); width * height];
    let sky = EnvironmentLight::new(&uniform, width, height, LatLong::z_up()).unwrap();
    check_strategies(&sky, 2.0 * PI, 70, "uniform environment");
    let cosine = DirectLighting::new(LightingStrategy::CosineHemisphere, |w: F::Vec3| {
        sky.radiance(w)
    })
    .estimate(&mut Pcg32::new(1, 1), 1000);
    let tolerance = if F::MANTISSA_DIGITS < 30 { 1e-5 } else { 1e-13 };
    assert!((cosine.value - 2.0 * PI).abs() <= tolerance, "{cosine:?}");
    // A sun and a gradient: the exact pixel sum.
    let (width, height) = (32, 16);
    let image: Vec<f64> = (0..width * height)
        .map(|k| {
            let (i, j) = (k % width, k / width);
            let sun = if (i, j) == (5, 3) { 500.0 } else { 0.0 };
            sun + 0.2 + 0.8 * (1.0 - j as f64 / height as f64) + 0.1 * (i % 3) as f64
        })
        .collect();
    let exact = exact_environment_irradiance(&image, width, height);
    let map: Vec<F> = image.iter().map(|&x| F::from_f64(x)).collect();
    let light = EnvironmentLight::new(&map, width, height, LatLong::z_up()).unwrap();
    check_strategies(&light, exact, 71, "sun and sky");
    // A pole direction: no finite density, so pdf 0 and never sampled.
    assert_eq!(light.pdf(v::<F>(DVec3::Z)), F::ZERO);
    check_consistency(
        &light,
        None,
        if F::MANTISSA_DIGITS < 30 { 1e-2 } else { 1e-7 },
        "sun and sky",
    );
    // Tilted: light sampling and cosine sampling agree.
    let mut tilted = light.clone();
    tilted.set_orientation(LatLong::from_up(v::<F>(DVec3::new(0.6, 0.0, 0.8))));
    let radiance = |w: F::Vec3| tilted.radiance(w);
    let a =
        DirectLighting::light_sampling(&tilted, radiance).estimate(&mut Pcg32::new(2, 1), 2 * N);
    let b = DirectLighting::new(LightingStrategy::CosineHemisphere, radiance)
        .estimate(&mut Pcg32::new(2, 2), 8 * N);
    let sigma = (a.variance_of_mean + b.variance_of_mean).sqrt();
    assert!(
        (a.value - b.value).abs() <= 5.0 * sigma,
        "tilted map {a:?} {b:?}"
    );
}

#[test]
fn environments_f32() {
    environments::<f32>();
}

#[test]
fn environments_f64() {
    environments::<f64>();
}

/// Three strategies on a scene with a sky (0.1), a sphere light and a triangle light that do
/// not overlap: the multi-sample and one-sample estimators, both heuristics, within 5σ̂.
fn many_strategies<F: Float>() {
    let sphere =
        SphereLight::from_sphere(v::<F>(DVec3::new(0.0, 0.0, 3.0)), F::from_f64(0.5), F::TWO)
            .unwrap();
    let corners = [
        DVec3::new(1.0, 0.0, 1.0),
        DVec3::new(2.0, 0.0, 1.0),
        DVec3::new(1.0, 1.0, 1.0),
    ];
    let triangle = TriangleLight::new(
        v::<F>(corners[0]),
        v::<F>(corners[1]),
        v::<F>(corners[2]),
        F::ONE,
        PolygonSampling::SolidAngle,
    )
    .unwrap();
    let sky = 0.1;
    let radiance = |w: F::Vec3| {
        let s = sphere.radiance(w);
        let t = triangle.radiance(w);
        if s > F::ZERO {
            s
        } else if t > F::ZERO {
            t
        } else {
            F::from_f64(sky)
        }
    };
    let sin2 = (0.5f64 / 3.0).powi(2);
    let exact = sky * PI + (2.0 - sky) * PI * sin2 + (1.0 - sky) * lambert(&corners, 1.0);
    let slack = if F::MANTISSA_DIGITS < 30 { 1e-5 } else { 1e-12 };
    let counts = [
        (SamplingStrategy::CosineHemisphere, 1),
        (SamplingStrategy::Light(&sphere), 1),
        (SamplingStrategy::Light(&triangle), 2),
        (SamplingStrategy::UniformHemisphere, 0),
    ];
    let cosine = DirectLighting::new(LightingStrategy::CosineHemisphere, radiance)
        .estimate(&mut Pcg32::new(8, 0), 4 * N);
    assert!(
        within_5_sigma(&cosine, exact, slack),
        "{} cosine {cosine:?} vs {exact}",
        F::NAME
    );
    for heuristic in [MisHeuristic::Balance, MisHeuristic::Power] {
        let e = MultiSampleMis::new(&counts, heuristic, radiance)
            .unwrap()
            .estimate(&mut Pcg32::new(8, 1), N);
        assert!(
            within_5_sigma(&e, exact, slack),
            "{} multi {heuristic:?} {e:?} vs {exact}",
            F::NAME
        );
        // Four samples per term against cosine's one: at most the cosine variance.
        assert!(
            term_variance(&e) <= term_variance(&cosine),
            "{} multi {heuristic:?} variance",
            F::NAME
        );
        let probabilities = [
            (SamplingStrategy::CosineHemisphere, F::from_f64(0.5)),
            (SamplingStrategy::Light(&sphere), F::from_f64(0.25)),
            (SamplingStrategy::Light(&triangle), F::from_f64(0.25)),
            (SamplingStrategy::UniformHemisphere, F::ZERO),
        ];
        let e = OneSampleMis::new(&probabilities, heuristic, radiance)
            .unwrap()
            .estimate(&mut Pcg32::new(8, 2), 4 * N);
        assert!(
            within_5_sigma(&e, exact, slack),
            "{} one-sample {heuristic:?} {e:?} vs {exact}",
            F::NAME
        );
        assert!(
            term_variance(&e) <= 1.25 * term_variance(&cosine),
            "{} one-sample {heuristic:?} variance",
            F::NAME
        );
    }
}

#[test]
fn many_strategies_f32() {
    many_strategies::<f32>();
}

#[test]
fn many_strategies_f64() {
    many_strategies::<f64>();
}

fn weights<F: Float>() {
    let values = [
        F::ZERO,
        F::from_f64(1e-30),
        F::HALF,
        F::ONE,
        F::from_f64(3.0),
        F::max_value(),
        F::infinity(),
    ];
    for &a in &values {
        for &b in &values {
            for &c in &values {
                let strategies = [(F::ONE, a), (F::TWO, b), (F::HALF, c)];
                for heuristic in [balance_heuristic_n::<F>, power_heuristic_n::<F>] {
                    let w: Vec<F> = (0..3).map(|i| heuristic(i, &strategies)).collect();
                    for (i, &wi) in w.iter().enumerate() {
                        assert!(wi >= F::ZERO && wi <= F::ONE, "{strategies:?} {i} {wi}");
                        if strategies[i].1 == F::ZERO {
                            assert_eq!(wi, F::ZERO);
                        }
                    }
                    let sum: F = w.iter().copied().sum();
                    if a.is_finite() && b.is_finite() && c.is_finite() && a > F::ZERO {
                        assert!(
                            (sum.into_f64() - 1.0).abs() <= 1e-5,
                            "{strategies:?} sum {sum}"
                        );
                    }
                }
            }
        }
    }
    // Two strategies: the N-forms agree with the two-strategy functions.
    let (p, q) = (F::from_f64(0.7), F::from_f64(2.5));
    let pair = [(F::ONE, p), (F::TWO, q)];
    assert!(
        (balance_heuristic_n(0, &pair) - balance_heuristic(F::ONE, p, F::TWO, q)).abs()
            <= F::epsilon()
    );
    assert!(
        (power_heuristic_n(1, &pair) - power_heuristic(F::TWO, q, F::ONE, p)).abs() <= F::epsilon()
    );
    assert_eq!(balance_heuristic_n::<F>(0, &[]), F::ZERO);
    assert_eq!(power_heuristic_n(0, &[(F::ONE, F::ONE)]), F::ONE);
}

#[test]
fn weights_f32() {
    weights::<f32>();
}

#[test]
fn weights_f64() {
    weights::<f64>();
}

#[test]
fn constructors_refuse_bad_input() {
    let z = DVec3::Z;
    assert!(matches!(
        DiskLight::new(z, DVec3::ZERO, 1.0, 1.0),
        Err(EstimateError::InvalidLightParameter { name: "normal", .. })
    ));
    assert!(matches!(
        DiskLight::new(DVec3::X, z, 1.0, 1.0),
        Err(EstimateError::PointOnLightPlane { .. })
    ));
    assert!(matches!(
        DiskLight::new(z, z, -1.0, 1.0),
        Err(EstimateError::InvalidLightParameter { name: "radius", .. })
    ));
    assert!(matches!(
        DiskLight::new(z, z, 1.0, f64::NAN),
        Err(EstimateError::InvalidRadiance { .. })
    ));
    assert!(matches!(
        RectangleLight::new(
            DVec3::new(-0.5, -0.5, 0.0),
            DVec3::X,
            DVec3::Y,
            1.0,
            PolygonSampling::Area
        ),
        Err(EstimateError::LightGeometry { .. })
    ));
    assert!(matches!(
        RectangleLight::new(
            z,
            DVec3::X,
            DVec3::new(1.0, 1.0, 0.0),
            1.0,
            PolygonSampling::Area
        ),
        Err(EstimateError::LightGeometry { .. })
    ));
    assert!(matches!(
        TriangleLight::new(
            DVec3::X,
            DVec3::Y,
            DVec3::new(1.0, 1.0, 0.0),
            1.0,
            PolygonSampling::Area
        ),
        Err(EstimateError::LightGeometry { .. })
    ));
    assert!(matches!(
        TriangleLight::new(z, DVec3::X + z, DVec3::Y + z, -1.0, PolygonSampling::Area),
        Err(EstimateError::InvalidRadiance { .. })
    ));
    assert!(matches!(
        SphereLight::from_sphere(DVec3::new(0.0, 0.0, 0.5), 1.0, 1.0),
        Err(EstimateError::InsideSphereLight { .. })
    ));
    let map = LatLong::<f64>::z_up();
    assert!(matches!(
        EnvironmentLight::new(&[1.0; 5], 2, 3, map),
        Err(EstimateError::EnvironmentTable { .. })
    ));
    assert!(matches!(
        EnvironmentLight::new(&[0.0; 6], 2, 3, map),
        Err(EstimateError::EnvironmentTable { .. })
    ));
    assert!(matches!(
        EnvironmentLight::new(&[1.0, f64::INFINITY], 2, 1, map),
        Err(EstimateError::InvalidRadiance { .. })
    ));
    let radiance = |_w: DVec3| 1.0;
    let bad = [
        (SamplingStrategy::CosineHemisphere, 0.5),
        (SamplingStrategy::UniformHemisphere, 0.4),
    ];
    assert!(matches!(
        OneSampleMis::new(&bad, MisHeuristic::Balance, radiance),
        Err(EstimateError::SelectionProbabilitiesSum { .. })
    ));
    let bad = [
        (SamplingStrategy::CosineHemisphere, -0.5),
        (SamplingStrategy::UniformHemisphere, 1.5),
    ];
    assert!(matches!(
        OneSampleMis::new(&bad, MisHeuristic::Balance, radiance),
        Err(EstimateError::InvalidSelectionProbability { index: 0, .. })
    ));
    let none: [(SamplingStrategy<f64>, u32); 1] = [(SamplingStrategy::CosineHemisphere, 0)];
    assert!(MultiSampleMis::new(&none, MisHeuristic::Power, radiance).is_err());
    for error in [
        EstimateError::InvalidRadiance { radiance: -1.0 },
        EstimateError::SelectionProbabilitiesSum { sum: 0.9 },
        EstimateError::PointOnLightPlane { distance: 0.0 },
    ] {
        assert!(!format!("{error}").is_empty());
    }
}
