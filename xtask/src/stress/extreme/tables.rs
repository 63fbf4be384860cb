//! Extreme tables: sizes, dynamic ranges, zeros and subnormal weights, for every table type.

use super::*;

/// A deterministic pseudo-random value in `[0, 1)` for index `i`.
fn hash01(i: u64) -> f64 {
    let mut z = i.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    (z >> 11) as f64 / (1u64 << 53) as f64
}

fn every_table<F: Float>(family: &mut Family, label: &str, values: &[F], us: &[F]) {
    let n = values.len();
    family.try_one(
        &format!("{label}: PiecewiseConstant1D"),
        || PiecewiseConstant1D::new(values, F::ZERO, F::ONE),
        |s| continuous_fault(s, us).or_else(|| discrete_fault(s, us)),
    );
    family.try_one(
        &format!("{label}: PiecewiseLinear1D"),
        || PiecewiseLinear1D::new(values, F::ZERO, F::ONE),
        |s| continuous_fault_with(s, us, 0),
    );
    family.try_one(
        &format!("{label}: AliasTable"),
        || AliasTable::new(values),
        |s| discrete_fault(s, us),
    );
    let width = (1..=n)
        .rev()
        .find(|w| n.is_multiple_of(*w) && w * w <= n)
        .map_or(1, |w| n / w);
    family.try_one(
        &format!("{label}: PiecewiseConstant2D {width}×{}", n / width),
        || PiecewiseConstant2D::new(values, width, n / width, [F::ZERO; 2], [F::ONE; 2]),
        |map| {
            for (k, &u0) in us.iter().enumerate() {
                let u = [u0, us[(k * 31 + 7) % us.len()]];
                let p = map.sample(u);
                let pdf = map.pdf(p);
                let (x, y) = (p.to_array()[0], p.to_array()[1]);
                if !(x >= F::ZERO
                    && x <= F::ONE
                    && y >= F::ZERO
                    && y <= F::ONE
                    && pdf > F::ZERO
                    && pdf.is_finite())
                {
                    return Some(format!("sample({u:?}) = ({x:e}, {y:e}) with pdf {pdf:e}"));
                }
            }
            None
        },
    );
}

pub(super) fn tables<F: Float>(quick: bool, report: &mut Report) {
    let us = uniforms::<F>();
    let mut family = Family::new(format!("tables of one entry [{}]", F::NAME));
    for v in [
        F::ONE,
        F::from_f64(f64::from(f32::from_bits(1))),
        F::max_value(),
        F::ZERO,
        F::nan(),
    ] {
        every_table(&mut family, &format!("[{v:e}]"), &[v], &us);
    }
    family.finish(report);

    let big = if quick { 1usize << 20 } else { 1 << 24 };
    let values: Vec<F> = (0..big as u64)
        .map(|i| {
            if i % 8 == 3 {
                F::ZERO
            } else {
                F::from_f64(hash01(i) * 10.0)
            }
        })
        .collect();
    let mut family = Family::new(format!("tables of {big} entries [{}]", F::NAME));
    every_table(
        &mut family,
        &format!("{big} pseudo-random, 1/8 zero"),
        &values,
        &us,
    );
    drop(values);
    family.finish(report);

    let mut family = Family::new(format!("values spanning 1e-38 .. 1e38 [{}]", F::NAME));
    let span: Vec<F> = (0..=760)
        .map(|k| F::from_f64(10f64.powf(-38.0 + f64::from(k) / 10.0)))
        .collect();
    every_table(&mut family, "761 geometric", &span, &us);
    let mut alternating = span.clone();
    alternating.reverse();
    for (k, v) in alternating.iter_mut().enumerate() {
        if k % 2 == 1 {
            *v = F::from_f64(1e-38);
        }
    }
    every_table(&mut family, "alternating 1e38 and 1e-38", &alternating, &us);
    family.finish(report);

    let mut family = Family::new(format!("denormal weights [{}]", F::NAME));
    let tiny = F::min_positive_value() * F::from_f64(2f64.powi(-20));
    let smallest = F::from_f64(if F::MANTISSA_DIGITS == 24 {
        f64::from(f32::from_bits(1))
    } else {
        f64::from_bits(1)
    });
    every_table(
        &mut family,
        "1000 × smallest subnormal",
        &[smallest; 1000],
        &us,
    );
    every_table(
        &mut family,
        "subnormal ramp",
        &(1..=64).map(|k| tiny * F::from_u64(k)).collect::<Vec<_>>(),
        &us,
    );
    every_table(
        &mut family,
        "[1, subnormal, 0, subnormal]",
        &[F::ONE, smallest, F::ZERO, tiny],
        &us,
    );
    family.finish(report);

    // A single non-zero bin among 10⁶: every uniform must land in it.
    let n = 1_000_000usize;
    let hot = 654_321usize;
    let mut single = vec![F::ZERO; n];
    single[hot] = F::from_f64(0.3);
    let lattice: Vec<F> = {
        let step = if quick { 251u64 } else { 1 };
        let count = 1u64 << 24;
        let mut v: Vec<F> = (0..count)
            .step_by(step as usize)
            .map(|k| F::from_f64(k as f64 / count as f64))
            .collect();
        v.push(F::ONE_MINUS_EPSILON);
        v.extend(us.iter().copied());
        v
    };
    let mut family = Family::new(format!(
        "one non-zero bin among 10⁶, on the 2⁻²⁴ lattice [{}]",
        F::NAME
    ));
    let lands =
        |index: usize, u: F| (index != hot).then(|| format!("u = {u:e} picked bin {index}"));
    family.try_one(
        "PiecewiseConstant1D",
        || PiecewiseConstant1D::new(&single, F::ZERO, F::ONE),
        |s| {
            lattice
                .iter()
                .find_map(|&u| lands(s.sample_discrete(u).index, u))
                .or_else(|| {
                    lattice.iter().find_map(|&u| {
                        let x = s.sample(u);
                        (s.bin_of(x) != hot || !(s.pdf(x) > F::ZERO))
                            .then(|| format!("sample({u:e}) = {x:e} outside the bin"))
                    })
                })
        },
    );
    family.try_one(
        "AliasTable",
        || AliasTable::new(&single),
        |s| {
            lattice
                .iter()
                .find_map(|&u| lands(s.sample_discrete(u).index, u))
        },
    );
    family.try_one(
        "PiecewiseConstant2D 1000×1000",
        || PiecewiseConstant2D::new(&single, 1000, 1000, [F::ZERO; 2], [F::ONE; 2]),
        |map| {
            let (column, row) = (hot % 1000, hot / 1000);
            let grid = if quick { 256 } else { 2048 };
            let mut axis: Vec<F> = (0..grid)
                .map(|k| F::from_f64(f64::from(k) / f64::from(grid)))
                .collect();
            axis.push(F::ONE_MINUS_EPSILON);
            for &a in &axis {
                for &b in &axis {
                    let p = map.sample([a, b]).to_array();
                    let (c, r) = (
                        (p[0].into_f64() * 1000.0) as usize,
                        (p[1].into_f64() * 1000.0) as usize,
                    );
                    if c != column || r != row || !(map.pdf(map.sample([a, b])) > F::ZERO) {
                        return Some(format!("u = ({a:e}, {b:e}) sampled cell ({c}, {r})"));
                    }
                }
            }
            None
        },
    );
    family.finish(report);
}
