#include "PythonValues.h"

#include <QJsonArray>
#include <QJsonObject>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace py = pybind11;

namespace variplan::python {

py::object toPython(const QJsonValue& value)
{
    switch (value.type()) {
    case QJsonValue::Bool: return py::bool_(value.toBool());
    case QJsonValue::Double: {
        // A whole number within int range reads as int ("intervals": 30), like json.loads.
        const double d = value.toDouble();
        if (std::floor(d) == d && std::abs(d) < 9.0e15) return py::int_(static_cast<long long>(d));
        return py::float_(d);
    }
    case QJsonValue::String: return py::str(value.toString().toStdString());
    case QJsonValue::Array: {
        py::list list;
        for (const QJsonValue& v : value.toArray()) list.append(toPython(v));
        return list;
    }
    case QJsonValue::Object: {
        py::dict dict;
        const QJsonObject o = value.toObject();
        for (auto it = o.begin(); it != o.end(); ++it) dict[py::str(it.key().toStdString())] = toPython(it.value());
        return dict;
    }
    case QJsonValue::Null:
    case QJsonValue::Undefined: break;
    }
    return py::none();
}

QJsonValue toJson(py::handle value, const std::string& key)
{
    if (value.is_none()) return QJsonValue(QJsonValue::Null);
    if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
    if (py::isinstance<py::int_>(value)) return static_cast<double>(value.cast<long long>());
    if (py::isinstance<py::float_>(value) || (py::hasattr(value, "__float__") && !py::isinstance<py::str>(value) &&
                                                 !py::isinstance<py::sequence>(value))) {
        const double d = value.cast<double>();
        if (!std::isfinite(d)) raiseError(key + ": must be a finite number");
        return d;
    }
    if (py::isinstance<py::str>(value)) return QString::fromStdString(value.cast<std::string>());
    if (py::isinstance<py::dict>(value)) {
        QJsonObject o;
        for (auto [k, v] : value.cast<py::dict>()) {
            if (!py::isinstance<py::str>(k)) raiseError(key + ": keys must be strings");
            const std::string name = k.cast<std::string>();
            o.insert(QString::fromStdString(name), toJson(v, key.empty() ? name : key + "." + name));
        }
        return o;
    }
    // Lists, tuples and NumPy arrays (a 2x2 weight matrix as an array of rows).
    if (py::isinstance<py::sequence>(value) || py::hasattr(value, "tolist")) {
        const py::object seq = py::hasattr(value, "tolist") ? value.attr("tolist")() : py::reinterpret_borrow<py::object>(value);
        QJsonArray a;
        int i = 0;
        for (py::handle v : seq) a.append(toJson(v, key + "[" + std::to_string(i++) + "]"));
        return a;
    }
    raiseError(key + ": a " + std::string(py::str(py::type::handle_of(value).attr("__name__"))) +
               " is not a JSON value (number, string, bool, list, dict or None)");
}

py::array_t<double> toArray(const Eigen::VectorXd& v)
{
    py::array_t<double> a(v.size());
    std::copy(v.data(), v.data() + v.size(), a.mutable_data());
    return a;
}

py::array_t<double> toRowsArray(const Eigen::MatrixXd& columns)
{
    // Column-major dof x N holds point after point: the memory of a row-major N x dof array.
    py::array_t<double> a({columns.cols(), columns.rows()});
    std::copy(columns.data(), columns.data() + columns.size(), a.mutable_data());
    return a;
}

py::dict csvColumns(const std::string& text)
{
    std::vector<std::string> names;
    std::vector<std::vector<double>> values;
    std::size_t pos = 0;
    bool header = true;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        std::string_view line(text.data() + pos, end - pos);
        pos = end + 1;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (line.empty()) continue;
        std::size_t column = 0;
        for (std::size_t start = 0;; ++column) {
            const std::size_t comma = std::min(line.find(',', start), line.size());
            const std::string_view field = line.substr(start, comma - start);
            if (header) {
                names.emplace_back(field);
                values.emplace_back();
            } else if (column < values.size()) {
                double d = std::numeric_limits<double>::quiet_NaN();
                const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), d);
                if (ec != std::errc() || ptr != field.data() + field.size()) d = std::numeric_limits<double>::quiet_NaN();
                values[column].push_back(d);
            }
            if (comma == line.size()) break;
            start = comma + 1;
        }
        header = false;
    }
    py::dict columns;
    for (std::size_t i = 0; i < names.size(); ++i) {
        py::array_t<double> a(static_cast<py::ssize_t>(values[i].size()));
        std::copy(values[i].begin(), values[i].end(), a.mutable_data());
        columns[py::str(names[i])] = a;
    }
    return columns;
}

void raiseError(const std::string& message) { throw std::invalid_argument(message); }

}  // namespace variplan::python
