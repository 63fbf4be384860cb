//! Every `InversionError` variant, constructed through the public constructors.

use mc_inversion::{
    AliasTable, Bilinear, ConditionalBilinear2D, Exponential, InversionError,
    IrregularPiecewiseLinear1D, Linear, PiecewiseBilinear2D, PiecewiseConstant1D,
    PiecewiseConstant2D, PiecewiseLinear1D, PowerLaw, Tent, TruncatedExponential,
    WeightedReservoir,
};

/// An `InvalidParameter` to compare with: [`assert_error`] compares these by name and value only
/// (the requirement text is checked to be there, not word for word).
fn parameter(name: &'static str, value: f64) -> InversionError {
    InversionError::InvalidParameter {
        name,
        value,
        requirement: "",
    }
}

fn assert_error<T: core::fmt::Debug>(result: Result<T, InversionError>, expected: InversionError) {
    let error = result.unwrap_err();
    if let (
        InversionError::InvalidParameter {
            name,
            value,
            requirement,
        },
        InversionError::InvalidParameter {
            name: expected_name,
            value: expected_value,
            ..
        },
    ) = (error, expected)
    {
        assert_eq!(name, expected_name);
        assert!(value == expected_value || (value.is_nan() && expected_value.is_nan()));
        assert!(!requirement.is_empty());
        assert!(error.to_string().contains(requirement), "{error}");
        return;
    }
    // NaN values compare by their Display.
    assert_eq!(format!("{error}"), format!("{expected}"));
    assert_eq!(
        core::mem::discriminant(&error),
        core::mem::discriminant(&expected)
    );
    let dynamic: &dyn core::error::Error = &error;
    assert!(!dynamic.to_string().is_empty());
}

#[test]
fn empty_table() {
    assert_eq!(
        PiecewiseConstant1D::<f32>::new(&[], 0.0, 1.0),
        Err(InversionError::EmptyTable)
    );
    assert_eq!(
        PiecewiseLinear1D::<f64>::new(&[], 0.0, 1.0),
        Err(InversionError::EmptyTable)
    );
    assert_eq!(AliasTable::<f32>::new(&[]), Err(InversionError::EmptyTable));
    assert_eq!(
        PiecewiseConstant2D::<f64>::new(&[], 0, 3, [0.0; 2], [1.0; 2]),
        Err(InversionError::EmptyTable)
    );
    assert_eq!(
        PiecewiseConstant2D::<f64>::new(&[], 3, 0, [0.0; 2], [1.0; 2]),
        Err(InversionError::EmptyTable)
    );
    assert_eq!(
        InversionError::EmptyTable.to_string(),
        "the table is empty: each length and dimension must be ≥ 1"
    );
}

#[test]
fn too_few_entries() {
    assert_eq!(
        PiecewiseLinear1D::<f32>::new(&[1.0], 0.0, 1.0),
        Err(InversionError::TooFewEntries {
            minimum: 2,
            found: 1
        })
    );
}

#[test]
fn invalid_entry_names_its_index() {
    assert_eq!(
        PiecewiseConstant1D::<f64>::new(&[1.0, 2.0, -0.5], 0.0, 1.0),
        Err(InversionError::InvalidEntry {
            index: 2,
            value: -0.5
        })
    );
    assert_error(
        AliasTable::<f32>::new(&[1.0, f32::NAN]),
        InversionError::InvalidEntry {
            index: 1,
            value: f64::NAN,
        },
    );
    assert_eq!(
        PiecewiseLinear1D::<f64>::new(&[f64::INFINITY, 1.0], 0.0, 1.0),
        Err(InversionError::InvalidEntry {
            index: 0,
            value: f64::INFINITY
        })
    );
    // Row-major in 2D: row 1, column 2 of a 3-wide table.
    assert_eq!(
        PiecewiseConstant2D::<f32>::new(
            &[1.0, 1.0, 1.0, 1.0, 1.0, f32::NEG_INFINITY],
            3,
            2,
            [0.0; 2],
            [1.0; 2]
        ),
        Err(InversionError::InvalidEntry {
            index: 5,
            value: f64::NEG_INFINITY
        })
    );
    // -0.0 is a zero, not a negative entry.
    assert!(AliasTable::<f64>::new(&[-0.0, 1.0]).is_ok());
}

/// `AllZero` carries how many entries there were, all zero.
#[test]
fn all_zero() {
    let zero = |entries| Some(InversionError::AllZero { entries });
    assert_eq!(
        PiecewiseConstant1D::<f32>::new(&[0.0, 0.0], 0.0, 1.0).err(),
        zero(2)
    );
    assert_eq!(
        PiecewiseLinear1D::<f64>::new(&[0.0, -0.0, 0.0], 0.0, 1.0).err(),
        zero(3)
    );
    assert_eq!(AliasTable::<f64>::new(&[0.0]).err(), zero(1));
    assert_eq!(AliasTable::<f32>::new(&[0.0; 7]).err(), zero(7));
    assert_eq!(
        PiecewiseConstant2D::<f32>::new(&[0.0; 6], 3, 2, [0.0; 2], [1.0; 2]).err(),
        zero(6)
    );
    assert_eq!(
        PiecewiseBilinear2D::<f64>::new(&[0.0; 6], 2, 3, [0.0; 2], [1.0; 2]).err(),
        zero(6)
    );
    assert_eq!(
        IrregularPiecewiseLinear1D::<f64>::new(&[0.0, 1.0, 3.0, 4.0], &[0.0; 4]).err(),
        zero(4)
    );
    // Linear's two end values, Bilinear's four corners.
    assert_eq!(Linear::<f32>::new(0.0, 0.0).err(), zero(2));
    assert_eq!(Bilinear::<f64>::new([0.0; 4]).err(), zero(4));
}

/// `SumOverflow` carries how many entries were summed: the table's length, one slice's for a
/// conditional table, the weights offered for a reservoir.
#[test]
fn sum_overflow() {
    let overflow = |entries| Some(InversionError::SumOverflow { entries });
    let huge = [f64::MAX, f64::MAX];
    assert_eq!(
        PiecewiseConstant1D::<f64>::new(&huge, 0.0, 1.0).err(),
        overflow(2)
    );
    assert_eq!(
        PiecewiseConstant1D::<f64>::new(&[1.0, f64::MAX, f64::MAX], 0.0, 1.0).err(),
        overflow(3)
    );
    assert_eq!(
        PiecewiseLinear1D::<f64>::new(&huge, 0.0, 1.0).err(),
        overflow(2)
    );
    assert_eq!(AliasTable::<f64>::new(&huge).err(), overflow(2));
    // Past the eight interleaved partial sums of the alias table's sum.
    assert_eq!(AliasTable::<f64>::new(&[f64::MAX; 11]).err(), overflow(11));
    assert_eq!(
        PiecewiseConstant2D::<f64>::new(&huge, 2, 1, [0.0; 2], [1.0; 2]).err(),
        overflow(2)
    );
    assert_eq!(
        PiecewiseBilinear2D::<f64>::new(&[f64::MAX; 6], 3, 2, [0.0; 2], [1.0; 2]).err(),
        overflow(6)
    );
    // One slice of four entries, of a two-slice table.
    let mut values = [1.0f64; 8];
    values[4..].fill(f64::MAX);
    assert_eq!(
        ConditionalBilinear2D::<f64, 1>::new(&values, 2, 2, [0.0; 2], [1.0; 2], [&[0.0, 1.0]])
            .err(),
        overflow(4)
    );
    // A reservoir: the weights offered so far (a zero one too), with the one that overflowed.
    let mut reservoir = WeightedReservoir::<u8, f64>::new();
    reservoir.add(0, f64::MAX, 0.5).unwrap();
    reservoir.add(1, 0.0, 0.5).unwrap();
    let before = reservoir;
    assert_eq!(reservoir.add(2, f64::MAX, 0.5).err(), overflow(3));
    // A merge: both reservoirs' counts.
    assert_eq!(reservoir.merge(before, 0.5).err(), overflow(4));
    assert_eq!(reservoir, before);
}

/// `SizeOverflow` carries the size asked for, exactly (past `usize`), and the limit.
#[test]
fn size_overflow() {
    let too_big = |requested, limit| Some(InversionError::SizeOverflow { requested, limit });
    let twice = usize::MAX as u128 * 2;
    assert_eq!(
        PiecewiseConstant2D::<f32>::new(&[1.0], usize::MAX, 2, [0.0; 2], [1.0; 2]).err(),
        too_big(twice, usize::MAX)
    );
    assert_eq!(
        PiecewiseBilinear2D::<f64>::new(&[1.0], 3, usize::MAX, [0.0; 2], [1.0; 2]).err(),
        too_big(usize::MAX as u128 * 3, usize::MAX)
    );
    let conditional = |columns, rows| {
        ConditionalBilinear2D::<f64, 1>::new(
            &[1.0],
            columns,
            rows,
            [0.0; 2],
            [1.0; 2],
            [&[0.0, 1.0]],
        )
        .err()
    };
    // columns × rows overflows.
    assert_eq!(conditional(usize::MAX, 2), too_big(twice, usize::MAX));
    // columns × rows = 2^(bits − 1) fits, times the 2 slices does not.
    let half = usize::MAX / 2 + 1;
    assert_eq!(conditional(half, 1), too_big(half as u128 * 2, usize::MAX));
}

#[test]
fn length_mismatch() {
    assert_eq!(
        PiecewiseConstant2D::<f64>::new(&[1.0; 3], 2, 2, [0.0; 2], [1.0; 2]),
        Err(InversionError::LengthMismatch {
            expected: 4,
            found: 3
        })
    );
}

#[test]
fn invalid_domain() {
    let domain = |min: f64, max: f64| InversionError::InvalidDomain { min, max };
    assert_eq!(
        PiecewiseConstant1D::<f64>::new(&[1.0], 1.0, 1.0),
        Err(domain(1.0, 1.0))
    );
    assert_eq!(
        PiecewiseConstant1D::<f64>::new(&[1.0], 2.0, 1.0),
        Err(domain(2.0, 1.0))
    );
    assert_eq!(
        PiecewiseLinear1D::<f32>::new(&[1.0, 1.0], 0.0, f32::INFINITY),
        Err(domain(0.0, f64::INFINITY))
    );
    assert_error(
        PiecewiseConstant1D::<f32>::new(&[1.0], f32::NAN, 1.0),
        domain(f64::NAN, 1.0),
    );
    // The width overflows f64.
    assert_eq!(
        PiecewiseConstant1D::<f64>::new(&[1.0], -f64::MAX, f64::MAX),
        Err(domain(-f64::MAX, f64::MAX))
    );
    // So narrow that the f32 density overflows.
    let narrow = 1e-39f32;
    assert_eq!(
        PiecewiseConstant1D::<f32>::new(&[1.0], 0.0, narrow),
        Err(domain(0.0, narrow as f64))
    );
    assert_eq!(
        PiecewiseConstant2D::<f64>::new(&[1.0], 1, 1, [0.0, 0.0], [1.0, -1.0]),
        Err(domain(0.0, -1.0))
    );
}

#[test]
fn unrepresentable_bin() {
    // 1000 bins over [1000, 1000.001]: f32's spacing there is 6.1e-5, a bin is 1e-6 wide.
    let error = PiecewiseConstant1D::<f32>::new(&[1.0; 1000], 1000.0, 1000.001).unwrap_err();
    assert!(
        matches!(error, InversionError::UnrepresentableBin { .. }),
        "{error:?}"
    );
    // The same table is fine in f64.
    assert!(PiecewiseConstant1D::<f64>::new(&[1.0; 1000], 1000.0, 1000.001).is_ok());
    // A probability that rounds to 0 in f32.
    assert_eq!(
        AliasTable::<f32>::new(&[1e30, 1e-30]),
        Err(InversionError::UnrepresentableBin { index: 1 })
    );
    let error = PiecewiseLinear1D::<f32>::new(&[1.0; 1001], 1000.0, 1000.001).unwrap_err();
    assert!(
        matches!(error, InversionError::UnrepresentableBin { .. }),
        "{error:?}"
    );
}

#[test]
fn invalid_parameter_names_the_parameter() {
    assert_error(Exponential::<f32>::new(0.0), parameter("rate", 0.0));
    assert_error(Exponential::<f64>::new(-1.0), parameter("rate", -1.0));
    assert_error(
        Exponential::<f64>::new(f64::INFINITY),
        parameter("rate", f64::INFINITY),
    );
    assert_error(
        Exponential::<f32>::new(f32::NAN),
        parameter("rate", f64::NAN),
    );
    // So small that ln(2²⁴)/λ overflows f32.
    assert_error(
        Exponential::<f32>::new(1e-38),
        parameter("rate", 1e-38f32 as f64),
    );
    assert_error(PowerLaw::<f32>::new(0.0), parameter("exponent", 0.0));
    assert_error(PowerLaw::<f64>::new(-0.5), parameter("exponent", -0.5));
    assert_error(
        PowerLaw::<f64>::new(f64::INFINITY),
        parameter("exponent", f64::INFINITY),
    );
    assert_error(
        PowerLaw::<f32>::new(f32::NAN),
        parameter("exponent", f64::NAN),
    );
    // So small that ε or more of the mass lies below the smallest positive value: 91% in f32
    // and 49% in f64 at a = 10⁻³.
    assert_error(
        PowerLaw::<f32>::new(1e-3),
        parameter("exponent", 1e-3f32 as f64),
    );
    assert_error(
        PowerLaw::<f32>::new(0.154),
        parameter("exponent", 0.154f32 as f64),
    );
    assert!(PowerLaw::<f32>::new(0.1544).is_ok());
    assert_error(PowerLaw::<f64>::new(1e-3), parameter("exponent", 1e-3));
    assert_error(PowerLaw::<f64>::new(0.0484), parameter("exponent", 0.0484));
    assert!(PowerLaw::<f64>::new(0.0485).is_ok());
    // Above 1/ε, where the density changes by more than a factor e from one float to the next.
    assert_error(
        PowerLaw::<f32>::new(8_388_609.0),
        parameter("exponent", 8_388_609.0),
    );
    assert!(PowerLaw::<f32>::new(8_388_608.0).is_ok());
    assert_error(PowerLaw::<f64>::new(4.6e15), parameter("exponent", 4.6e15));
    assert!(PowerLaw::<f64>::new(4.5e15).is_ok());
    assert_error(
        TruncatedExponential::<f64>::new(-1.0, 1.0),
        parameter("rate", -1.0),
    );
    assert_error(
        TruncatedExponential::<f64>::new(f64::INFINITY, 1.0),
        parameter("rate", f64::INFINITY),
    );
    assert_error(
        TruncatedExponential::<f32>::new(1.0, 0.0),
        parameter("max", 0.0),
    );
    assert_error(
        TruncatedExponential::<f64>::new(1.0, f64::NAN),
        parameter("max", f64::NAN),
    );
    assert_error(Linear::<f64>::new(-1.0, 1.0), parameter("a", -1.0));
    assert_error(
        Linear::<f32>::new(1.0, f32::INFINITY),
        parameter("b", f64::INFINITY),
    );
    assert_error(Tent::<f64>::new(0.0), parameter("radius", 0.0));
    assert_error(Tent::<f32>::new(-2.0), parameter("radius", -2.0));
    // The tent's peak 1/r overflows f32.
    assert_error(
        Tent::<f32>::new(1e-39),
        parameter("radius", 1e-39f32 as f64),
    );
}

#[test]
fn every_variant_displays() {
    let all = [
        InversionError::EmptyTable,
        InversionError::TooFewEntries {
            minimum: 2,
            found: 1,
        },
        InversionError::InvalidEntry {
            index: 3,
            value: -1.0,
        },
        InversionError::AllZero { entries: 5 },
        InversionError::SumOverflow { entries: 6 },
        InversionError::SizeOverflow {
            requested: 1 << 70,
            limit: usize::MAX,
        },
        InversionError::LengthMismatch {
            expected: 4,
            found: 3,
        },
        InversionError::InvalidDomain { min: 1.0, max: 0.0 },
        InversionError::UnrepresentableBin { index: 7 },
        InversionError::InvalidParameter {
            name: "rate",
            value: 0.0,
            requirement: "must be finite and > 0",
        },
    ];
    for error in all {
        let text = error.to_string();
        assert!(!text.is_empty());
        match error {
            InversionError::InvalidEntry { .. } => assert!(text.contains('3')),
            InversionError::UnrepresentableBin { .. } => assert!(text.contains('7')),
            InversionError::InvalidParameter { .. } => assert!(text.contains("rate")),
            InversionError::AllZero { .. } => assert!(text.contains('5')),
            InversionError::SumOverflow { .. } => assert!(text.contains('6')),
            InversionError::SizeOverflow { .. } => {
                assert!(text.contains("1180591620717411303424"))
            }
            _ => {}
        }
    }
}

/// Found by fuzzing: tables whose integral h·Σv underflows or overflows f64 (shared/REFERENCE.md
/// asks for a typed error, not a silent 0 or ∞).
#[test]
fn integral_not_representable() {
    let underflow = PiecewiseConstant1D::<f64>::new(
        &[4.26063622573e-313],
        5.940911144672374e-212,
        5.964208835435795e-212,
    );
    assert!(
        matches!(underflow, Err(InversionError::IntegralNotRepresentable { integral }) if integral == 0.0)
    );
    let overflow = PiecewiseLinear1D::<f64>::new(
        &[16256.0, 0.0, 0.0, 0.0],
        -3.1148476585837685e307,
        -1.0899788637011422e-175,
    );
    assert!(
        matches!(overflow, Err(InversionError::IntegralNotRepresentable { integral }) if integral == f64::INFINITY)
    );
    let overflow_2d = mc_inversion::PiecewiseConstant2D::<f64>::new(
        &[8064.0],
        1,
        1,
        [-7.344271817183209e307, -1.8033161361681887e-130],
        [-2.2181357552966516e130, 0.0],
    );
    assert!(matches!(
        overflow_2d,
        Err(InversionError::IntegralNotRepresentable { .. })
    ));
    assert!(
        format!(
            "{}",
            InversionError::IntegralNotRepresentable { integral: 0.0 }
        )
        .contains("integral")
    );
}

/// Messages say what a valid value is, count in the right number, and print numbers as a person
/// reads them (not "1 entries", "0e0" or 45 zeros).
#[test]
fn messages_are_readable() {
    let rate = Exponential::<f64>::new(-2.0).unwrap_err().to_string();
    assert_eq!(rate, "`rate` = -2: must be finite and > 0");
    let exponent = PowerLaw::<f32>::new(0.125).unwrap_err().to_string();
    assert_eq!(
        exponent,
        "`exponent` = 0.125: must be finite, ≥ about 0.1544 (less than ε of the mass below the smallest positive f32) and ≤ 1/ε = 2²³ (the density changing by less than a factor e per ulp)"
    );
    let one = PiecewiseLinear1D::<f32>::new(&[1.0], 0.0, 1.0)
        .unwrap_err()
        .to_string();
    assert!(one.contains("has 1 entry,"), "{one}");
    let tiny = PiecewiseConstant1D::<f32>::new(&[1.0, -1e-45], 0.0, 1.0)
        .unwrap_err()
        .to_string();
    assert!(tiny.contains("e-45:") && !tiny.contains("0000"), "{tiny}");
    let zero = InversionError::InvalidDomain { min: 0.0, max: 0.0 }.to_string();
    assert!(zero.contains("[0, 0]"), "{zero}");
}

/// The messages of the variants that carry a count or a size, word for word: what was given,
/// and what is valid.
#[test]
fn count_and_size_messages_say_the_valid_range() {
    let message = |error: InversionError| error.to_string();
    assert_eq!(
        message(InversionError::AllZero { entries: 1 }),
        "the only entry is zero: it must be > 0"
    );
    assert_eq!(
        message(InversionError::AllZero { entries: 4 }),
        "all 4 entries are zero: at least one must be > 0"
    );
    assert_eq!(
        Linear::<f64>::new(0.0, 0.0).unwrap_err().to_string(),
        "all 2 entries are zero: at least one must be > 0"
    );
    assert_eq!(
        message(InversionError::SumOverflow { entries: 1 }),
        "the sum of 1 entry overflows f64: it must be at most f64::MAX (rescale the entries)"
    );
    assert_eq!(
        AliasTable::<f64>::new(&[f64::MAX; 3])
            .unwrap_err()
            .to_string(),
        "the sum of 3 entries overflows f64: it must be at most f64::MAX (rescale the entries)"
    );
    // Past u32 and usize: the size is exact.
    assert_eq!(
        message(InversionError::SizeOverflow {
            requested: 36893488147419103230,
            limit: 4294967295,
        }),
        "a table size of 36893488147419103230 is over the limit of 4294967295"
    );
    #[cfg(target_pointer_width = "64")]
    assert_eq!(
        PiecewiseConstant2D::<f32>::new(&[1.0], usize::MAX, 2, [0.0; 2], [1.0; 2])
            .unwrap_err()
            .to_string(),
        "a table size of 36893488147419103230 is over the limit of 18446744073709551615"
    );
}
