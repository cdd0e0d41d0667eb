#pragma once
// Conversions between the core's values and Python's: JSON values (the project document) as plain
// Python objects, Eigen vectors and matrices as NumPy arrays (copies: the arrays outlive the run),
// and a plan CSV's columns by name.

#include <Eigen/Core>
#include <QJsonValue>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

namespace variplan::python {

/// JSON -> dict, list, float, int (a whole number in int range), bool, str, None.
pybind11::object toPython(const QJsonValue& value);
/// The reverse; throws variplan.Error naming `key` for a value JSON cannot hold (a NaN, an object
/// whose keys are not strings, a type of its own).
QJsonValue toJson(pybind11::handle value, const std::string& key);

pybind11::array_t<double> toArray(const Eigen::VectorXd& v);
/// A column-major `dof x N` matrix as an `N x dof` array (one row per point or sample).
pybind11::array_t<double> toRowsArray(const Eigen::MatrixXd& columns);

/// The columns of a CSV text with a header row, by header name, as float arrays (the same doubles
/// as the text: it prints shortest round-trip values). Fields that are not numbers become NaN.
pybind11::dict csvColumns(const std::string& text);

/// Raises variplan.Error with `message` (the CLI's field-keyed text).
[[noreturn]] void raiseError(const std::string& message);

}  // namespace variplan::python
