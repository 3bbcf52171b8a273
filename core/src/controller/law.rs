//! The tank's update rule, the one place where the exact bookkeeping and the
//! paper's ODE differ (docs/controller.md §5-§6 and §10).

use super::plan::Plan;
use super::sampled::port_work;
use super::step::{Keeper, Memory, StoredTank, TankMemory};
use crate::config::{ForceSensing, TankParams};
use crate::error::{ControlError, TankFailure};
use crate::impedance::ConstantImpedance;
use crate::sample::Sample;
use crate::tank::TankFunction;
use crate::tuning::BOOKING_RANGE;
use crate::Vector;
use core::fmt;

/// What a law reads of its controller: its tank's parameters and function,
/// how `F_ext` is sensed, its constant impedance, and its valve search.
pub(crate) trait Parts<const N: usize> {
    fn tank_params(&self) -> &TankParams;
    fn tank_function(&self) -> TankFunction;
    fn sensing(&self) -> ForceSensing;
    fn impedance(&self) -> &ConstantImpedance<N>;
    /// The largest valve that keeps the predicted tank at `need` (§6).
    fn choose_valve(&self, p: &Plan<N>, need: f64) -> (f64, f64);
}

/// How a [`TankController`](crate::TankController) books its tank and opens
/// its valve: one type per [`TankUpdate`](crate::TankUpdate), [`ExactUpdate`]
/// or [`PaperUpdate`] (and [`AnyController::Exact`](crate::AnyController::Exact)
/// or `::Paper` holds it). Sealed: the two laws are the crate's.
pub trait TankLaw: sealed::Law {}

/// [`TankUpdate::Exact`](crate::TankUpdate::Exact): discrete-time energy
/// bookkeeping (docs/controller.md §5) and the predictive valve (§6),
/// passive at any step size.
#[derive(Clone, Copy, Debug, Default)]
pub struct ExactUpdate;

/// [`TankUpdate::Paper`](crate::TankUpdate::Paper): the paper's ODE
/// (25)/(36), forward Euler from the samples, with the on/off gates (8) and
/// (26) (docs/controller.md §10), kept to test its claims.
#[derive(Clone, Copy, Debug, Default)]
pub struct PaperUpdate;

impl TankLaw for ExactUpdate {}
impl TankLaw for PaperUpdate {}

/// The tank at a sample, as booked for the step that ended there.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Booked {
    /// `T`, J.
    pub tank: f64,
    /// The paper's ODE: `x_t`, which it integrates (the exact bookkeeping
    /// books `T`, and `x_t` is computed only when read).
    pub x_t: Option<f64>,
    /// Exact: 1 if the step stored all its energy, 0 if a full tank refused
    /// some. Paper: eq. (8) at `T(t_k)`.
    pub sigma: f64,
    /// Exact: `T` before the cap at `T_max`. Paper: `T`.
    pub uncapped: f64,
    /// The port's work over the step, where the law booked it (the exact
    /// bookkeeping, after the first sample), so that the memory carries the
    /// same number without computing it again.
    pub port: Option<f64>,
}

pub(crate) mod sealed {
    use super::*;

    /// The three steps of a law, in the order the controller takes them.
    #[allow(private_interfaces, private_bounds)]
    pub trait Law: Clone + fmt::Debug + Send + Sync + 'static {
        /// Whose memory this law keeps.
        const KEEPER: Keeper;

        /// Step 1: the tank at this sample, from the step that just ended
        /// (booked with the error `e` and the storage `v_c` the step assumed).
        fn book<const N: usize>(
            c: &impl Parts<N>,
            prev: Option<(&Memory<N>, &TankMemory<N>)>,
            s: &Sample<N>,
            e: &Vector<N>,
            v_c: f64,
        ) -> Result<Booked, ControlError>;

        /// Step 2: how much of the time-varying part the tank lets through
        /// next, and the `T` predicted for the next sample with it (NaN: not
        /// predicted), keeping `reserve` J above `T_min`.
        fn valve<const N: usize>(
            c: &impl Parts<N>,
            plan: &Plan<N>,
            booked: &Booked,
            reserve: f64,
        ) -> (f64, f64);

        /// Step 3: what the memory keeps of the tank.
        fn remember<const N: usize>(
            c: &impl Parts<N>,
            plan: &Plan<N>,
            booked: &Booked,
            valve: f64,
        ) -> Result<StoredTank, ControlError>;
    }
}

// (the sealed trait cannot be named outside the crate, so neither can the
// crate's types in its items)
#[allow(private_interfaces, private_bounds)]
impl sealed::Law for ExactUpdate {
    const KEEPER: Keeper = Keeper::Exact;

    fn book<const N: usize>(
        c: &impl Parts<N>,
        prev: Option<(&Memory<N>, &TankMemory<N>)>,
        s: &Sample<N>,
        e: &Vector<N>,
        v_c: f64,
    ) -> Result<Booked, ControlError> {
        // Everything that left V_c over the step and did not come in through
        // the port (F_ext held, so its work is F_ext . de) went into the tank;
        // everything that came into V_c otherwise was paid by it. Energy that
        // would overfill the tank is dissipated.
        let params = c.tank_params();
        let (booked, port) = match prev {
            None => (params.t_0, None),
            Some((m, tank)) => {
                let port = port_work(c.sensing(), m, s, e);
                let scale = v_c.abs().max(m.impedance_energy.abs()).max(port.abs());
                // (a NaN among them is out of range too; f64::max would drop it)
                let range = BOOKING_RANGE * params.t_min;
                if !(v_c.abs() <= range && m.impedance_energy.abs() <= range && port.abs() <= range)
                {
                    return Err(ControlError::Tank {
                        t: s.t,
                        reason: TankFailure::StorageOutOfRange {
                            storage: scale,
                            t_min: params.t_min,
                        },
                    });
                }
                let booked =
                    tank.stored.energy(c.tank_function()) + port - (v_c - m.impedance_energy);
                (booked, Some(port))
            }
        };
        let (tank, sigma) = if booked > params.t_max {
            (params.t_max, 0.0)
        } else {
            (booked, 1.0)
        };
        Ok(Booked {
            tank,
            x_t: None,
            sigma,
            uncapped: booked,
            port,
        })
    }

    fn valve<const N: usize>(
        c: &impl Parts<N>,
        plan: &Plan<N>,
        _booked: &Booked,
        reserve: f64,
    ) -> (f64, f64) {
        c.choose_valve(plan, c.tank_params().t_min + reserve)
    }

    fn remember<const N: usize>(
        _c: &impl Parts<N>,
        _plan: &Plan<N>,
        booked: &Booked,
        _valve: f64,
    ) -> Result<StoredTank, ControlError> {
        Ok(StoredTank::Energy(booked.tank))
    }
}

// (the sealed trait cannot be named outside the crate, so neither can the
// crate's types in its items)
#[allow(private_interfaces, private_bounds)]
impl sealed::Law for PaperUpdate {
    const KEEPER: Keeper = Keeper::Paper;

    fn book<const N: usize>(
        c: &impl Parts<N>,
        prev: Option<(&Memory<N>, &TankMemory<N>)>,
        s: &Sample<N>,
        _e: &Vector<N>,
        _v_c: f64,
    ) -> Result<Booked, ControlError> {
        let params = c.tank_params();
        let f = c.tank_function();
        let t_0 = params.t_0;
        let x_t = match prev.map(|(m, tank)| (m.t, tank.stored)) {
            None => f.paper_initial_state(t_0),
            Some((t, StoredTank::State { x_t, rate })) => x_t + (s.t - t) * rate,
            Some((_, stored)) => stored.state(f),
        };
        if !x_t.is_finite() {
            return Err(ControlError::Tank {
                t: s.t,
                reason: TankFailure::StateNotFinite {
                    function: f.name(),
                    x_t,
                    t_0,
                },
            });
        }
        let tank = f.energy(x_t);
        if !tank.is_finite() {
            return Err(ControlError::Tank {
                t: s.t,
                reason: TankFailure::EnergyOverflow { x_t },
            });
        }
        // eq. (8)
        Ok(Booked {
            tank,
            x_t: Some(x_t),
            sigma: if tank <= params.t_max { 1.0 } else { 0.0 },
            uncapped: tank,
            port: None,
        })
    }

    /// The gate of (26).
    fn valve<const N: usize>(
        c: &impl Parts<N>,
        _plan: &Plan<N>,
        booked: &Booked,
        _reserve: f64,
    ) -> (f64, f64) {
        let gate = if booked.tank >= c.tank_params().t_min {
            1.0
        } else {
            0.0
        };
        (gate, f64::NAN)
    }

    /// (25)/(36): the tank pays F_w^T e' while open and stores e'^T D_c e'
    /// while sigma = 1.
    fn remember<const N: usize>(
        c: &impl Parts<N>,
        plan: &Plan<N>,
        booked: &Booked,
        valve: f64,
    ) -> Result<StoredTank, ControlError> {
        let f = c.tank_function();
        let imp = c.impedance();
        let e_dot = plan.e_dot;
        let f_w = imp.inertia_force(&(plan.e_dd_open - plan.e_dd_closed)) * valve;
        let x_t = booked.x_t.unwrap_or_else(|| f.state(booked.tank));
        let rate = f.paper_rate(
            x_t,
            booked.sigma,
            e_dot.dot(&imp.damping.mul(&e_dot)),
            f_w.dot(&e_dot),
        );
        if !rate.is_finite() {
            return Err(ControlError::Tank {
                t: plan.s.t,
                reason: TankFailure::SingularRate {
                    rate,
                    x_t,
                    port_gain: f.port_gain(x_t),
                },
            });
        }
        Ok(StoredTank::State { x_t, rate })
    }
}
