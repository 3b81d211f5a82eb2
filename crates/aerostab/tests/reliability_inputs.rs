//! Absurd inputs give a clear refusal, never a "converged"/"trimmed" result carrying a
//! non-finite number (issue 14 cases): a level trim at 1e-300 m/s, a steady-sideslip trim with
//! a weight of 1e308 N (eq. 12 overflows to an infinite speed), and a sweep asked for more
//! worker threads than the cap.

use aerostab::envelope::analytic::AnalyticAircraft;
use aerostab::envelope::grid::{Axis, Grid};
use aerostab::envelope::sweep::{sweep, RowSink, SweepOptions, MAX_THREADS};
use aerostab::model::Aircraft;
use aerostab::trim::{self, LevelSpec, SideslipSpec, Untrimmable};

#[test]
fn level_trim_at_an_absurd_speed_is_not_converged() {
    let ac = Aircraft::f16();
    let out = trim::trim_level(
        &ac,
        &LevelSpec {
            speed: 1e-300,
            ..Default::default()
        },
        None,
    );
    assert!(out.trim().is_none(), "{out:?}");
}

#[test]
fn sideslip_trim_with_weight_1e308_is_refused() {
    let ac = Aircraft::f16();
    let spec = SideslipSpec {
        alpha: 10f64.to_radians(),
        beta: 5f64.to_radians(),
        theta: 0.0,
        altitude: 3000.0,
        weight: Some(1e308),
    };
    match trim::trim_sideslip(&ac, &spec, None) {
        trim::SideslipOutcome::Untrimmable {
            reason: Untrimmable::InvalidSpec { message },
            ..
        } => assert!(message.contains("speed"), "{message}"),
        other => panic!("expected a refusal, got {other:?}"),
    }
}

struct Discard;
impl RowSink for Discard {
    fn row(
        &mut self,
        _alpha_index: usize,
        _row: &[aerostab::envelope::point::PointResult],
        _prepared: Option<String>,
    ) -> aerostab::Result<()> {
        Ok(())
    }
}

#[test]
fn too_many_threads_is_an_error() {
    let grid = Grid {
        alpha: Axis::new(0.0, 10.0, 5.0).unwrap(),
        beta: Axis::new(0.0, 5.0, 5.0).unwrap(),
    };
    let opts = SweepOptions {
        threads: MAX_THREADS + 1,
        ..Default::default()
    };
    let e = sweep(
        &AnalyticAircraft::default(),
        &grid,
        &opts,
        &mut Discard,
        &|_| {},
    )
    .unwrap_err();
    assert!(e.to_string().contains("threads"), "{e}");
}
