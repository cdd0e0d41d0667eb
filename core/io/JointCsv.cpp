#include "io/JointCsv.h"

#include "dynamics/TimedJointTrajectory.h"
#include "io/FileIo.h"
#include "io/CsvNumber.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace variplan {

namespace {
std::vector<std::string> splitCsv(const std::string& line)
{
    std::vector<std::string> fields;
    std::string field;
    std::istringstream in(line);
    while (std::getline(in, field, ',')) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    return fields;
}

IkStatus statusFromString(const std::string& s, const std::string& where)
{
    for (auto st : {IkStatus::Converged, IkStatus::MaxIterations, IkStatus::Unreachable, IkStatus::NotSolved})
        if (toString(st) == s) return st;
    throw FileFormatError(where + ": unknown status '" + s + "'");
}
}  // namespace

std::string jointCsvText(const Path& path, const PathIkResult& result, const JointCsvOptions& options)
{
    const int dof = static_cast<int>(result.joints.rows());
    std::string out = "index,x_ref,y_ref";
    for (int j = 0; j < dof; ++j) out += ",q" + std::to_string(j + 1);
    out += ",x,y,error,iterations";
    if (options.workerColumn) out += ",worker";
    out += ",status";
    if (options.dynamics) {
        out += ",t";
        for (int j = 0; j < dof; ++j) out += ",tau" + std::to_string(j + 1);
        out += ",power,work";
    }
    out += '\n';
    out.reserve(out.size() + result.size() * static_cast<std::size_t>(24 * (dof + 6)));
    for (std::size_t i = 0; i < result.size(); ++i) {
        const PointRecord& p = result.points[i];
        const bool solved = p.status != IkStatus::NotSolved;
        out += std::to_string(i);
        out += ',' + formatDouble(path.points[i].x()) + ',' + formatDouble(path.points[i].y());
        for (int j = 0; j < dof; ++j)
            out += ',' + formatDouble(result.joints(j, static_cast<Eigen::Index>(i)));
        out += ',' + formatDouble(solved ? p.reached.x() : std::numeric_limits<double>::quiet_NaN());
        out += ',' + formatDouble(solved ? p.reached.y() : std::numeric_limits<double>::quiet_NaN());
        out += ',' + formatDouble(solved ? p.error : std::numeric_limits<double>::quiet_NaN());
        out += ',' + std::to_string(p.iterations);
        if (options.workerColumn) out += ',' + std::to_string(p.worker);
        out += ',';
        out += toString(p.status);
        if (const TimedDynamics* d = options.dynamics) {
            const auto c = static_cast<Eigen::Index>(i);
            out += ',' + formatDouble(options.dt * static_cast<double>(i));
            for (int j = 0; j < dof; ++j) out += ',' + formatDouble(d->torque(j, c));
            out += ',' + formatDouble(d->power[c]) + ',' + formatDouble(d->energy[c]);
        }
        out += '\n';
    }
    return out;
}

void writeJointCsv(const std::string& fileName, const Path& path, const PathIkResult& result,
                   const JointCsvOptions& options)
{
    writeFileAtomically(fileName, jointCsvText(path, result, options));
}

JointCsvContents parseJointCsv(const std::string& text, const std::string& sourceName)
{
    std::istringstream in(text);
    std::string line;
    if (!std::getline(in, line)) throw FileFormatError(sourceName + ": empty file");
    const auto header = splitCsv(line);
    // Expected: index,x_ref,y_ref,q1..qn,x,y,error,iterations[,worker],status
    JointCsvContents c;
    // Columns: index,x_ref,y_ref,q1..qn,x,y,error,iterations[,worker],status[,t,tau1..taun,power,work]
    const auto statusIt = std::find(header.begin(), header.end(), "status");
    const int statusCol = static_cast<int>(statusIt - header.begin());
    c.hasWorkerColumn = statusIt != header.end() && statusCol > 0 && header[static_cast<std::size_t>(statusCol - 1)] == "worker";
    const int dof = statusCol - 7 - (c.hasWorkerColumn ? 1 : 0);
    if (header.size() < 3 || header[0] != "index" || header[1] != "x_ref" || header[2] != "y_ref" ||
        statusIt == header.end() || dof < 1)
        throw FileFormatError(sourceName + ":1: not a joint CSV header (index,x_ref,y_ref,q1..qn,x,y,...,status)");
    std::vector<std::vector<double>> q;
    int lineNo = 1;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.empty()) continue;
        const auto f = splitCsv(line);
        const std::string where = sourceName + ":" + std::to_string(lineNo);
        if (f.size() != header.size())
            throw FileFormatError(where + ": expected " + std::to_string(header.size()) + " fields, got " +
                                  std::to_string(f.size()));
        auto num = [&](std::size_t k) {
            double v = 0.0;
            if (!parseDouble(f[k], v)) throw FileFormatError(where + ": column '" + header[k] + "' is not a number");
            return v;
        };
        c.path.points.emplace_back(num(1), num(2));
        std::vector<double> row(static_cast<std::size_t>(dof));
        for (int j = 0; j < dof; ++j) row[static_cast<std::size_t>(j)] = num(static_cast<std::size_t>(3 + j));
        q.push_back(std::move(row));
        PointRecord p;
        std::size_t k = static_cast<std::size_t>(3 + dof);
        p.reached = {num(k), num(k + 1)};
        p.error = num(k + 2);
        // Whole numbers in their field's range: a cast of 5e8 to the worker's int16 is undefined
        // behaviour (found by fuzz_joint-csv).
        auto whole = [&](std::size_t col, double min, double max) {
            const double v = num(col);
            if (!(v >= min && v <= max) || v != std::floor(v))
                throw FileFormatError(where + ": column '" + header[col] + "' must be a whole number in " + formatDouble(min) +
                                      " .. " + formatDouble(max) + ", got " + f[col]);
            return v;
        };
        p.iterations = static_cast<std::int32_t>(whole(k + 3, 0, std::numeric_limits<std::int32_t>::max()));
        if (c.hasWorkerColumn) p.worker = static_cast<std::int16_t>(whole(k + 4, -1, std::numeric_limits<std::int16_t>::max()));
        p.status = statusFromString(f[static_cast<std::size_t>(statusCol)], where);
        c.result.points.push_back(p);
    }
    c.result.joints.resize(dof, static_cast<Eigen::Index>(q.size()));
    for (std::size_t i = 0; i < q.size(); ++i)
        for (int j = 0; j < dof; ++j) c.result.joints(j, static_cast<Eigen::Index>(i)) = q[i][static_cast<std::size_t>(j)];
    return c;
}

JointCsvContents readJointCsv(const std::string& fileName)
{
    return parseJointCsv(readFileText(fileName), fileName);
}

}  // namespace variplan
