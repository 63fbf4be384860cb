//! Every catalogue entry that draws directions carries a [`Warp2D`] hook with instances of the
//! generic checks, or a recorded reason ([`Entry::no_warp`]) why not; every 2D sampler of the
//! plane a hook or a reason. What an entry draws is read off its validation cases that take
//! two uniforms, each sampled at the centre of the square (the QMC rows, which draw a seed
//! from three uniforms, and the 1D samplers are not 2D warps).

use super::{ENTRIES, Entry, Warp2D};
use crate::suite::Sizes;
use mc_validate::erased::Point;

/// What an entry's validation cases draw: (some direction, some point of the plane).
fn draws(entry: &Entry) -> (bool, bool) {
    let (mut direction, mut planar) = (false, false);
    for case in (entry.cases_f64)(Sizes::new(true, None)) {
        if case.sampler.uniforms != 2 {
            continue;
        }
        let u = [0.5f64; 2];
        match case.sampler.sample(&u) {
            Point::Direction(..) => direction = true,
            Point::Planar(..) => planar = true,
            _ => {}
        }
    }
    (direction, planar)
}

/// The direction instances of a hook's generic checks.
fn checked_directions(warp: &Warp2D) -> usize {
    (warp.checked_f64)()
        .iter()
        .filter(|c| matches!(c, super::warps::Checked::Direction { .. }))
        .count()
}

#[test]
fn every_direction_or_planar_entry_has_a_warp_hook_or_a_reason() {
    let mut missing = Vec::new();
    let mut directions = 0;
    for entry in ENTRIES {
        let (direction, planar) = draws(entry);
        directions += usize::from(direction);
        match (&entry.warp, entry.no_warp) {
            (Some(warp), Some(why)) => assert!(
                direction && checked_directions(warp) == 0,
                "{}: a reason ({why}) besides a hook that needs none",
                entry.name
            ),
            (Some(warp), None) => {
                // A direction entry's hook runs the generic checks, not only the stress suite.
                assert!(
                    !direction || checked_directions(warp) > 0,
                    "{}: draws directions but its hook checks none",
                    entry.name
                );
            }
            (None, Some(why)) => assert!(
                direction || planar,
                "{}: a reason for no warp hook ({why}) but it draws neither directions nor \
                 points of the plane",
                entry.name
            ),
            (None, None) if direction || planar => missing.push(entry.name),
            (None, None) => {}
        }
    }
    assert!(
        missing.is_empty(),
        "draw directions or points of the plane with neither a warp hook nor a reason: {missing:?}"
    );
    // The classification itself: 14 entries draw directions today (a case list that stopped
    // sampling would otherwise pass this test vacuously).
    assert_eq!(directions, 14, "direction-drawing entries");
}
