//! How much work and output a scenario asks for, checked when it is read, before any flow field
//! is built or file written (docs/scenario.md, "Limits").
//!
//! The time step of `time_step = "auto"` comes from the same rule the run uses
//! (`towline_core::integrate::step_size`), so a duration that would take 10¹⁶ RK4 steps is
//! refused at once instead of running with no end.

use super::model::{Scenario, TimeStep};
use crate::error::ScenarioError;
use towline_core::cable::{Cable, EndCondition};
use towline_core::integrate::{step_size, AdaptiveParameters, IntegratorKind, StepControl};

/// The most time steps one run may take (about a day of computing for a 60-segment cable).
pub const MAX_STEPS: f64 = 1e9;
/// The most output frames one run may record.
pub const MAX_FRAMES: f64 = 1e6;
/// The most node positions one run may record (frames × nodes): 2·10⁷, about 1.6 GB in memory
/// and as much again as VTK text.
pub const MAX_NODE_FRAMES: f64 = 2e7;

/// The work a scenario asks for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WorkEstimate {
    /// The time step the run will use, s (for `"auto"`, from the documented rule).
    pub time_step: f64,
    /// Time steps.
    pub steps: f64,
    /// Output frames (including t = 0 and the end).
    pub frames: f64,
    /// Frames × nodes.
    pub node_frames: f64,
}

impl Scenario {
    /// The discretised cable of the scenario.
    pub fn cable(&self) -> Result<Cable, ScenarioError> {
        let end = match self.anchor {
            Some(a) => EndCondition::Anchored(a),
            None => EndCondition::Free,
        };
        Cable::new(self.cable, self.end_body, self.segments, end).map_err(|e| match e {
            towline_core::TowlineError::InvalidParameter { name, value, rule } => self.invalid(name, value, rule),
            other => self.invalid("cable", "(the cable)", other.to_string()),
        })
    }

    /// The time step the run will take, s: the fixed one, or the automatic rule's.
    pub fn time_step(&self, cable: &Cable) -> f64 {
        let contact = (self.vehicle.model.has_surface() && self.contact.enabled).then_some(&self.contact.parameters);
        match (self.simulation.time_step, self.simulation.integrator) {
            (TimeStep::Fixed(dt), _) => dt,
            (TimeStep::Auto, IntegratorKind::Rk4) => {
                // The stream past the end body is at most the vehicle's speed plus the current.
                step_size::rk4_auto_in_stream(cable, &self.environment, contact, self.vehicle.speed + self.current.norm())
            }
            (TimeStep::Auto, IntegratorKind::Implicit) => step_size::implicit_auto(self.simulation.output_interval),
        }
    }

    /// How the run chooses its steps: fixed (a numeric `time_step`, or RK4's automatic rule), or
    /// adaptive (`"auto"` with the implicit integrator: docs/theory.md "Adaptive implicit steps").
    pub fn step_control(&self, cable: &Cable) -> StepControl {
        let sim = &self.simulation;
        match (sim.time_step, sim.integrator) {
            (TimeStep::Auto, IntegratorKind::Implicit) => StepControl::Adaptive(AdaptiveParameters {
                tolerance: sim.tolerance,
                initial_step: 1e-3f64.min(sim.output_interval),
                max_step: sim.output_interval,
                ..AdaptiveParameters::default()
            }),
            _ => StepControl::Fixed(self.time_step(cable)),
        }
    }

    /// Of `keys`, the one the last `--set` gave; the first when none was set on the command line.
    fn last_given<'k>(&self, keys: &[&'k str]) -> &'k str {
        self.overrides.iter().rev().find_map(|o| keys.iter().find(|k| **k == o.key).copied()).unwrap_or(keys[0])
    }

    /// Checks the steps and output the scenario asks for against [`MAX_STEPS`], [`MAX_FRAMES`]
    /// and [`MAX_NODE_FRAMES`]; the error names the key that set the size and says by how much.
    pub fn check_work(&self) -> Result<WorkEstimate, ScenarioError> {
        let cable = self.cable()?;
        let sim = &self.simulation;
        let dt = self.time_step(&cable);
        let steps = (sim.duration / dt).ceil();
        let frames = (sim.duration / sim.output_interval).floor() + 2.0;
        let node_frames = frames * cable.nodes() as f64;
        let duration = format!("{}", sim.duration);
        if steps > MAX_STEPS {
            let how = match sim.time_step {
                TimeStep::Fixed(_) => format!("time_step = {dt:e} s"),
                TimeStep::Auto => format!("time_step = \"auto\" ({dt:.3e} s for this cable with {})", sim.integrator.name()),
            };
            let key = self.last_given(&["simulation.duration", "simulation.time_step"]);
            let value = if key == "simulation.duration" { duration } else { format!("{dt:e}") };
            return Err(self.invalid(
                key,
                value,
                format!(
                    "duration {} s at {how} takes {steps:.2e} steps; the limit is {MAX_STEPS:.0e} (shorten the run or take larger steps)",
                    sim.duration
                ),
            ));
        }
        if frames > MAX_FRAMES || node_frames > MAX_NODE_FRAMES {
            let key = self.last_given(&["simulation.duration", "simulation.output_interval"]);
            let value = if key == "simulation.duration" { duration } else { format!("{}", sim.output_interval) };
            return Err(self.invalid(
                key,
                value,
                format!(
                    "duration {} s at output_interval {} s records {frames:.3e} frames of {} nodes ({node_frames:.3e} node positions); the limits are {MAX_FRAMES:.0e} frames and {MAX_NODE_FRAMES:.0e} node positions (raise simulation.output_interval or shorten the run)",
                    sim.duration,
                    sim.output_interval,
                    cable.nodes()
                ),
            ));
        }
        Ok(WorkEstimate { time_step: dt, steps, frames, node_frames })
    }
}

#[cfg(test)]
mod tests {
    use crate::{Scenario, ScenarioError};

    fn blame(text: &str, set: &[&str]) -> (String, String, String) {
        let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
        match Scenario::from_str_with(text, "s.toml", &set).unwrap_err() {
            ScenarioError::Invalid { file, key, rule, .. } => (file, key, rule),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn an_auto_step_run_without_end_is_refused_naming_the_duration() {
        let (file, key, rule) = blame("[simulation]\nintegrator = \"rk4\"\n", &["simulation.duration=1e12"]);
        assert_eq!((file.as_str(), key.as_str()), ("--set simulation.duration=1e12", "simulation.duration"));
        assert!(rule.contains("auto") && rule.contains("steps") && rule.contains("1e9"), "{rule}");
        let (file, key, rule) = blame("[simulation]\nduration = 1e12\n", &[]);
        assert_eq!((file.as_str(), key.as_str()), ("s.toml", "simulation.duration"));
        assert!(rule.contains("steps"), "{rule}");
    }

    #[test]
    fn too_much_output_names_the_key_that_asked_for_it() {
        let (file, key, rule) = blame("[simulation]\nduration = 2000.0\ntime_step = 0.01\n", &["simulation.output_interval=1e-3"]);
        assert_eq!((file.as_str(), key.as_str()), ("--set simulation.output_interval=1e-3", "simulation.output_interval"));
        assert!(rule.contains("frames") && rule.contains("node positions"), "{rule}");
        let (_, key, _) =
            blame("[cable]\nsegments = 2000\n[simulation]\nduration = 1000.0\ntime_step = 0.01\noutput_interval = 0.05\n", &[]);
        assert_eq!(key, "simulation.duration");
    }

    #[test]
    fn the_bundled_scenarios_are_within_the_limits() {
        let w = Scenario::default_with(&[]).unwrap().check_work().unwrap();
        assert!(w.steps < 1e5 && w.frames > 100.0, "{w:?}");
    }
}
