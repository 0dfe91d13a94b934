//! Result files of `towline run` (docs/outputs.md), and the results policy every command that
//! writes follows: a staging folder or temporary file beside the destination, committed by
//! rename; never a user's file deleted or hidden; a failed or killed run never leaves a
//! half-written result that looks whole.

mod flow_vtk;
mod marker;
mod output_file;
mod plot;
mod results_dir;
mod study_plot;
mod summary;
mod tables;
pub mod temporary;
mod tension_range;
mod vtk;

pub use flow_vtk::{write_vti, write_vtu, Grid, GridData, VtkEncoding};
pub use marker::{Marker, ResultState, MARKER};
pub use output_file::{
    towline_flow_lines, towline_flow_lines_plot, towline_flow_sample, towline_stl, towline_vtk_xml, write_atomic, OutputFile, Signature,
    FLOW_LINES_HEADER, FLOW_LINES_PLOT_MARK, FLOW_SAMPLE_HEADER, VTK_XML_MARK,
};
pub use plot::{final_shape_svg, lines_svg, sweep_shapes_svg, Line};
pub use results_dir::{mark_folder, Committed, ResultsDir};
pub use study_plot::{regime_colour, region_map_svg, RegionPoint};
pub use summary::{EnergySummary, RegimeEvidenceSummary, RunError, Summary};
pub use tables::{write_final_shape, write_timeseries, TimeseriesRow};
pub use tension_range::{TensionRange, TensionStats};
pub use vtk::{vehicle_vtp, write_pvd_series, write_pvd_series_in, SeriesFrame};

use towline_core::Vec3;

/// The cable at one output time.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// Simulated time, s.
    pub time: f64,
    /// Node positions in frame E, m.
    pub positions: Vec<Vec3>,
    /// Node positions in the body frame S, m.
    pub body_positions: Vec<Vec3>,
    /// Node velocities in frame E, m/s.
    pub velocities: Vec<Vec3>,
    /// Tension at each node (mean of the adjacent segments' axial forces), N.
    pub tensions: Vec<f64>,
}
