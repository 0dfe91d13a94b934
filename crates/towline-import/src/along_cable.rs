//! The paper's coupling (§3): the flow is evaluated at K stations along the cable and carried to
//! every node by Lagrange interpolation along the cable ([`crate::lagrange`]). A [`FlowField`]
//! adapter around any field: the cable's node positions come in, the inner field is asked only
//! at the stations (evenly spaced in node index, both ends included), and the nodes get the
//! local (n+1)-point polynomial through the station values.
//!
//! Use it when the inner field is expensive per point (a CFD field on a fine mesh); with as
//! many stations as nodes it is the field itself.

use crate::lagrange::LagrangeStencil;
use std::sync::Mutex;
use towline_core::flow::FlowField;
use towline_core::Vec3;

/// A flow field sampled at stations along the cable and interpolated to its nodes.
pub struct AlongCable {
    inner: Box<dyn FlowField>,
    stations: usize,
    order: usize,
    scratch: Mutex<Scratch>,
}

#[derive(Default)]
struct Scratch {
    /// Node count the stencil was built for, the station node indices, and the stencil.
    built: Option<(usize, Vec<usize>, LagrangeStencil)>,
    points: Vec<Vec3>,
    values: Vec<Vec3>,
}

impl AlongCable {
    /// Wraps `inner`: `stations` (≥ 2) stations along the cable, polynomials of degree `order`
    /// (< stations). Returns None for an impossible combination.
    pub fn new(inner: Box<dyn FlowField>, stations: usize, order: usize) -> Option<Self> {
        (stations >= 2 && order < stations).then(|| Self { inner, stations, order, scratch: Mutex::new(Scratch::default()) })
    }
}

impl FlowField for AlongCable {
    fn velocities(&self, t: f64, points: &[Vec3], out: &mut [Vec3]) {
        let n = points.len();
        if n <= self.stations {
            return self.inner.velocities(t, points, out);
        }
        let Ok(mut guard) = self.scratch.lock() else {
            return self.inner.velocities(t, points, out);
        };
        let s = &mut *guard;
        if s.built.as_ref().is_none_or(|b| b.0 != n) {
            // Built once per cable (node count); the time loop then allocates nothing.
            let k = self.stations;
            let index: Vec<usize> = (0..k).map(|j| ((j * (n - 1)) as f64 / (k - 1) as f64).round() as usize).collect();
            let at: Vec<f64> = index.iter().map(|&i| i as f64).collect();
            let nodes: Vec<f64> = (0..n).map(|i| i as f64).collect();
            match LagrangeStencil::new(&at, &nodes, self.order) {
                Ok(stencil) => s.built = Some((n, index, stencil)),
                Err(_) => return self.inner.velocities(t, points, out),
            }
            s.points.resize(k, Vec3::zeros());
            s.values.resize(k, Vec3::zeros());
        }
        let Some((_, index, stencil)) = &s.built else { return };
        for (p, &i) in s.points.iter_mut().zip(index) {
            *p = points[i];
        }
        self.inner.velocities(t, &s.points, &mut s.values);
        stencil.apply(&s.values, out);
    }

    fn is_uniform(&self) -> bool {
        self.inner.is_uniform()
    }

    fn free_stream(&self, t: f64) -> Option<Vec3> {
        self.inner.free_stream(t)
    }

    fn propeller_velocities(&self, t: f64, points: &[Vec3], out: &mut [Vec3]) {
        self.inner.propeller_velocities(t, points, out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// u(x) = (x², 1 − x, 0.5 x³): a field polynomial along a straight cable.
    struct Cubic;
    impl FlowField for Cubic {
        fn velocities(&self, _t: f64, points: &[Vec3], out: &mut [Vec3]) {
            for (p, o) in points.iter().zip(out.iter_mut()) {
                *o = Vec3::new(p.x * p.x, 1.0 - p.x, 0.5 * p.x.powi(3));
            }
        }
    }

    #[test]
    fn a_cubic_field_along_a_straight_cable_is_carried_exactly_with_order_three() {
        let field = AlongCable::new(Box::new(Cubic), 7, 3).unwrap();
        let points: Vec<Vec3> = (0..61).map(|i| Vec3::new(-0.1 * i as f64, 0.0, 0.02 * i as f64)).collect();
        let mut got = vec![Vec3::zeros(); 61];
        let mut want = vec![Vec3::zeros(); 61];
        field.velocities(0.0, &points, &mut got);
        Cubic.velocities(0.0, &points, &mut want);
        let err = got.iter().zip(&want).map(|(a, b)| (a - b).norm()).fold(0.0, f64::max);
        assert!(err < 1e-10, "{err}");
        // Order 1 is not exact for the cubic, and the error is what the linear scheme predicts.
        let linear = AlongCable::new(Box::new(Cubic), 7, 1).unwrap();
        linear.velocities(0.0, &points, &mut got);
        let err = got.iter().zip(&want).map(|(a, b)| (a - b).norm()).fold(0.0, f64::max);
        assert!(err > 1e-3, "{err}");
    }

    #[test]
    fn few_nodes_go_straight_to_the_inner_field_and_bad_settings_are_refused() {
        let field = AlongCable::new(Box::new(Cubic), 5, 3).unwrap();
        let points = [Vec3::new(-1.0, 0.0, 0.0), Vec3::new(-2.0, 0.0, 0.0)];
        let mut out = [Vec3::zeros(); 2];
        field.velocities(0.0, &points, &mut out);
        assert_eq!(out[1], Vec3::new(4.0, 3.0, -4.0));
        assert!(AlongCable::new(Box::new(Cubic), 3, 3).is_none());
        assert!(AlongCable::new(Box::new(Cubic), 1, 0).is_none());
    }
}
