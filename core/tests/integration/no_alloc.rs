//! One controller step and one plant step allocate nothing, for N = 1, 3, 7,
//! including samples where the inertia floor is active.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use tank_impedance_core::{build_controller, ControllerKind, Plant, TankUpdate, Vector};
use tank_impedance_sim::scenario::{ForceProfile, Preset};

/// Counts the allocations of each thread: the other tests of this binary run
/// beside this one, in threads of their own. (A `const` thread-local without
/// a destructor allocates nothing itself; `try_with` covers a thread's end.)
struct Counting;
thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn steps_allocate_nothing<const N: usize>() {
    let sc = Preset::Random.scenario();
    let force = ForceProfile::new(&sc.force, N);
    for kind in ControllerKind::ALL {
        for update in [TankUpdate::Exact, TankUpdate::Paper] {
            let mut cfg = sc.controller_config::<N>();
            cfg.update = update;
            let mut c = build_controller(kind, &cfg).unwrap();
            let mut plant = Plant::new(
                sc.plant_params::<N>(),
                Vector::<N>::zeros(),
                Vector::<N>::zeros(),
            )
            .unwrap();
            // run from t = 0 (the plant caches its discretisation for dt), and
            // count over 46 s..48 s, across the zero of Lambda_d at 47.12 s
            let dt = sc.dt;
            let mut limited = 0;
            let mut run = |from: usize, to: usize, limited: &mut usize| {
                for k in from..to {
                    let t = k as f64 * dt;
                    let s = sc.sample::<N>(t, plant.x, plant.v, &force);
                    let step = c.evaluate(&s, dt).unwrap();
                    *limited += step.inertia_limited() as usize;
                    plant.step(step.f_tau(), &s.f_ext, dt);
                    c.commit(&step);
                }
            };
            run(0, 46_000, &mut limited);
            let before = allocations();
            run(46_000, 48_000, &mut limited);
            let after = allocations();
            assert_eq!(after - before, 0, "N={N} {kind:?} {update:?}");
            if kind != ControllerKind::Conventional {
                assert!(limited > 0, "the floor path was exercised");
            }
        }
    }
}

#[test]
fn no_allocation_in_the_step() {
    // the counter is this thread's: the steps run here, in the test's thread
    steps_allocate_nothing::<1>();
    steps_allocate_nothing::<3>();
    steps_allocate_nothing::<7>();
}
