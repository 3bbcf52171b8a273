//! The paper's section 5 at dt = 1 ms, t_end = 100 s: the conventional
//! controller fails (Fig. 3), both tanks stay bounded and passive.

use tank_impedance::control::ControllerKind;
use tank_impedance::scenario::Preset;
use tank_impedance::sim::{self, RunSpec};

#[test]
fn nine_paper_runs() {
    for p in Preset::ALL {
        let sc = p.scenario();
        assert_eq!((sc.dt, sc.t_end), (0.001, 100.0));
        for kind in ControllerKind::ALL {
            let r = sim::run::<1>(&sc, p.name(), RunSpec::new(kind), |_, _| {}).unwrap();
            let s = &r.summary;
            match kind {
                ControllerKind::Conventional => {
                    assert!(s.diverged || s.max_abs_error > 100.0, "{}: {s:?}", p.name());
                }
                _ => {
                    assert!(!s.diverged, "{} {kind:?}: {:?}", p.name(), r.message);
                    assert!(s.max_abs_error < 5.0, "{} {kind:?}: {}", p.name(), s.max_abs_error);
                    assert!(s.passivity_margin_min >= -1e-9, "{} {kind:?}: {}", p.name(), s.passivity_margin_min);
                    let (lo, hi) = (s.tank_energy_min.unwrap(), s.tank_energy_max.unwrap());
                    assert!(lo >= sc.tank.t_min - 1e-6 && hi <= sc.tank.t_max, "{lo} {hi}");
                    assert_eq!(r.samples, 100_001);
                }
            }
        }
    }
}
