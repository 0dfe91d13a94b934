//! towline's errors as Python exceptions, sorted as the command line sorts them into exit
//! codes: bad input (exit 2 there) raises `InputError`, a failure (exit 1) `RunError`. The
//! message is the command line's, word for word.

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use towline_app::AppError;

create_exception!(_towline, TowlineError, PyException, "Any error of towline's; the message is the command line's.");
create_exception!(
    _towline,
    InputError,
    TowlineError,
    "Bad input: a scenario key, a study file, points, a results folder refused. The message names the file (or `--set`), the key, the value and the rule; nothing was written."
);
create_exception!(
    _towline,
    RunError,
    TowlineError,
    "The work failed: a run that diverged, a flow field that could not be built, a file that could not be written."
);

/// Adds the exception classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("TowlineError", py.get_type::<TowlineError>())?;
    m.add("InputError", py.get_type::<InputError>())?;
    m.add("RunError", py.get_type::<RunError>())?;
    Ok(())
}

/// An application error as the Python exception of its kind.
pub fn to_py(e: AppError) -> PyErr {
    if e.is_bad_input() {
        InputError::new_err(e.to_string())
    } else {
        RunError::new_err(e.to_string())
    }
}

/// Bad input found by this front end (an argument the library never sees).
pub fn input(message: String) -> PyErr {
    InputError::new_err(message)
}
