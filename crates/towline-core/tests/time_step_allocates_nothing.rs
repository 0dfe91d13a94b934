//! The hot loop allocates nothing: after the integrators are built, steps of RK4 and of the
//! implicit integrator make no heap allocation (counted by a wrapping global allocator).

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};
use towline_core::cable::{Cable, CableProperties, EndBody, EndCondition};
use towline_core::flow::UniformFlow;
use towline_core::integrate::{GeneralizedAlpha, GeneralizedAlphaParameters, Integrator, Rk4};
use towline_core::kinematics::StraightMotion;
use towline_core::statics::seed;
use towline_core::system::CableSystem;

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn steps_make_no_heap_allocation() {
    let cable = Cable::new(CableProperties::default(), EndBody::default(), 60, EndCondition::Free).unwrap();
    let flow = UniformFlow::default();
    let motion = StraightMotion { speed: 4.0 };
    let sys = CableSystem::new(&cable, &flow, &motion).with_tow_point(Default::default());
    let dir = seed::stream_direction(&sys, 0.0);
    let start = seed::straight_line(&sys, 0.0, &dir, 0.0);
    let mut integrators: Vec<(Box<dyn Integrator>, f64)> =
        vec![(Box::new(Rk4::new(&sys)), 8e-5), (Box::new(GeneralizedAlpha::new(&sys, GeneralizedAlphaParameters::default())), 1e-2)];
    for (integrator, dt) in integrators.iter_mut() {
        let mut state = start.clone();
        // The first step of the implicit integrator sizes its history; count from the second.
        integrator.step(&sys, &mut state, *dt).unwrap();
        let before = ALLOCATIONS.load(Ordering::Relaxed);
        for _ in 0..200 {
            integrator.step(&sys, &mut state, *dt).unwrap();
        }
        let made = ALLOCATIONS.load(Ordering::Relaxed) - before;
        assert_eq!(made, 0, "{made} allocations in 200 steps (dt = {dt})");
    }
}
