//! Flows given relative to the vehicle, in its body frame: the [`BodyField`] interface every
//! vehicle flow source offers (the built-in SUBOFF model, imported CFD), and the onset as one.
//! [`crate::vehicle_flow`] turns them into the cable's frame-E fluid velocity.

pub use towline_core::onset::Onset;
use towline_core::Vec3;

/// A velocity field relative to the body, in the body frame.
pub trait BodyField: Send + Sync {
    /// Fluid velocity relative to the body (m/s, body frame) at body-frame point `p` (m).
    fn relative_velocity(&self, p: &Vec3) -> Vec3;

    /// The part of [`Self::relative_velocity`] induced by a propeller (m/s, body frame): what
    /// the energy budget books as exchanged with the jet. Zero for a field without one.
    fn propeller_velocity(&self, _p: &Vec3) -> Vec3 {
        Vec3::zeros()
    }
}

/// The undisturbed stream relative to the body: `−V − Ω × x` (towline_core::onset).
impl BodyField for Onset {
    fn relative_velocity(&self, p: &Vec3) -> Vec3 {
        self.at(p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_onset_is_the_water_at_rest_seen_from_the_body() {
        let o = Onset::new(Vec3::new(4.0, 0.0, 0.0), Vec3::new(0.0, 0.0, 0.1));
        let p = Vec3::new(-2.0, 1.0, 0.0);
        assert_eq!(o.relative_velocity(&p), -o.velocity - o.angular_velocity.cross(&p));
    }
}
