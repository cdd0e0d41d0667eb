// variplan.Project: load, build from parameters, read and set fields by the document's key, validate,
// save. Edits go through the document's JSON (projectToJson -> one field -> projectFromJson), so a
// field is set exactly as a project file or the window sets it and refused with the same message.

#include "Bindings.h"
#include "PythonValues.h"

#include "io/ArmScenario.h"
#include "io/PathCsv.h"
#include "io/JsonReader.h"
#include "project/ProjectOptions.h"
#include "robots/RobotRegistry.h"
#include "run/ProjectRuns.h"

#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <pybind11/stl.h>

#include <algorithm>
#include <regex>

namespace py = pybind11;

namespace variplan::python {

namespace {

/// "serial-arm.robot.links[1].length" (the validation keys) -> "serial-arm.robot.links.1.length" (withField's).
std::string dottedKey(const std::string& key)
{
    static const std::regex index(R"(\[(\d+)\])");
    return std::regex_replace(key, index, ".$1");
}

/// A key under a version 1 section name ("pkm.robot.L") under its current one ("planar-pkm.robot.L"):
/// scripts written before the sections were named for their robot's kind keep working.
std::string withCurrentSection(const std::string& key)
{
    const std::size_t end = key.find_first_of(".[");
    const std::string section = key.substr(0, end);
    for (const auto& [before, now] : formerSectionNames())
        if (before == section) return now + (end == std::string::npos ? "" : key.substr(end));
    return key;
}

QJsonValue fieldAt(const QJsonObject& root, const std::string& givenKey)
{
    const std::string key = withCurrentSection(givenKey);
    QJsonValue node = root;
    for (const QString& part : QString::fromStdString(dottedKey(key)).split('.')) {
        if (node.isArray()) {
            bool ok = false;
            const int i = part.toInt(&ok);
            if (!ok || i < 0 || i >= node.toArray().size()) raiseError(key + ": no element " + part.toStdString());
            node = node.toArray().at(i);
        } else if (node.isObject() && node.toObject().contains(part)) {
            node = node.toObject().value(part);
        } else {
            raiseError(key + ": no such field in the project document (Project.to_dict() shows them)");
        }
    }
    return node;
}

void applyFolder(ProjectHandle& h)
{
    if (!h.folder.empty())
        for (auto& c : h.project.cases()) c->setBaseDirectory(h.folder);
}

/// The document -> project, every value checked as loadProject checks a file.
ProjectHandle fromJsonObject(const QJsonObject& json, std::string folder)
{
    ProjectHandle h{projectFromJson(json), std::move(folder)};
    applyFolder(h);
    if (const ValidationReport r = validateProject(h.project); !r.ok()) raiseError(r.text());
    return h;
}

void setField(ProjectHandle& h, const std::string& givenKey, const py::handle& value)
{
    const std::string key = withCurrentSection(givenKey);
    const QJsonObject edited = withField(projectToJson(h.project), dottedKey(key), toJson(value, key));
    ProjectHandle next{projectFromJson(edited), h.folder};  // type errors and unknown fields, by key
    applyFolder(next);
    // Only this field's own problems refuse the edit: two fields valid only together are set one
    // after the other; the rest is reported by validate() and by any run. The field is checked as
    // its robot's, active or not (validateProject checks the active robot's sections).
    Project checked = next.project;
    const std::string section = key.substr(0, key.find_first_of(".["));
    for (const auto& c : checked.cases()) {
        const auto owned = c->sections();
        if (std::find(owned.begin(), owned.end(), section) != owned.end()) {
            checked.activate(c->kind());
            break;
        }
    }
    const ValidationReport r = validateProject(checked);
    for (const FieldIssue& i : r.issues())
        if (r.find(key) == &i || r.covering(key) == &i) raiseError(i.message);
    h = std::move(next);
}

ProjectHandle loadHandle(const std::string& nameOrFile)
{
    ProjectHandle h{loadProject(nameOrFile), {}};
    const QFileInfo file(QString::fromStdString(nameOrFile));
    if (file.exists()) h.folder = file.absolutePath().toStdString();
    return h;
}

py::list robotList()
{
    py::list robots;
    for (const RegisteredRobot& r : registeredRobots()) {
        py::dict d;
        d["kind"] = r.kind;
        d["title"] = r.makeDefault()->title();
        d["file_format"] = r.fileFormat;
        d["built_ins"] = r.builtInNames();
        robots.append(d);
    }
    return robots;
}

}  // namespace

void bindProject(py::module_& m)
{
    // Bad input (a field, a file, an option): variplan.Error, a ValueError carrying the CLI's message.
    static PyObject* error = PyErr_NewExceptionWithDoc(
        "variplan.Error", "Bad input: the message names the field, file or option, as variplan-cli does.", PyExc_ValueError,
        nullptr);
    m.attr("Error") = py::handle(error);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const ScenarioError& e) {
            PyErr_SetString(error, e.what());
        } catch (const FileFormatError& e) {
            PyErr_SetString(error, e.what());
        } catch (const JsonFieldError& e) {
            PyErr_SetString(error, e.what());
        } catch (const std::invalid_argument& e) {
            PyErr_SetString(error, e.what());
        }
    });

    py::class_<CancelToken>(m, "CancelToken",
                            "Stops a running solve, plan or study from any thread: pass it as cancel=, call cancel().")
        .def(py::init<>())
        .def("cancel", &CancelToken::cancel)
        .def("reset", &CancelToken::reset)
        .def_property_readonly("cancelled", &CancelToken::isCancelled);

    m.def("robots", &robotList, "The robots VariPlan knows: kind, title, file format and built-in cases of each.");
    m.def(
        "scenarios",
        [] {
            std::vector<std::string> names;
            for (const RegisteredRobot& r : registeredRobots())
                for (const std::string& n : r.builtInNames()) names.push_back(n);
            return names;
        },
        "Every built-in case's name (what Project.load and variplan-cli take).");

    py::class_<ProjectHandle>(m, "Project",
                              "A project document: one case per robot, the active robot, the planner. Fields by their "
                              "document key, SI units: p['planar-pkm.planning.intervals'] = 10.")
        .def(py::init([] { return ProjectHandle{Project::defaults(), {}}; }), "The default project (the arm on the circle).")
        .def_static("load", &loadHandle, py::arg("name_or_file"),
            "A variplan-project file, a single-robot file or a built-in name (variplan.scenarios()).")
        .def_static(
            "from_dict", [](const py::dict& d) { return fromJsonObject(toJson(d, "").toObject(), {}); }, py::arg("document"),
            "A project from its document as a dict (format variplan-project; Project().to_dict() is a template).")
        .def_static(
            "from_json",
            [](const std::string& text) {
                QJsonParseError parse;
                const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(text), &parse);
                if (!doc.isObject())
                    raiseError("JSON: " + (parse.error != QJsonParseError::NoError ? parse.errorString().toStdString() + " at offset " +
                                                                                         std::to_string(parse.offset)
                                                                                   : std::string("not an object")));
                return fromJsonObject(doc.object(), {});
            },
            py::arg("text"))
        .def("to_dict", [](const ProjectHandle& h) { return toPython(projectToJson(h.project)); })
        .def("to_json", [](const ProjectHandle& h) { return projectJsonText(h.project); })
        .def(
            "save", [](const ProjectHandle& h, const std::string& file) { saveProjectFile(h.project, file); }, py::arg("file"),
            "Atomic save: a failed save leaves the previous file as it was.")
        .def("copy", [](const ProjectHandle& h) { return h; })
        .def("__copy__", [](const ProjectHandle& h) { return h; })
        .def("__deepcopy__", [](const ProjectHandle& h, const py::dict&) { return h; })
        .def_property(
            "name", [](const ProjectHandle& h) { return h.project.name; },
            [](ProjectHandle& h, const std::string& n) { h.project.name = n; })
        .def_property(
            "description", [](const ProjectHandle& h) { return h.project.description; },
            [](ProjectHandle& h, const std::string& d) { h.project.description = d; })
        .def_property(
            "robot", [](const ProjectHandle& h) { return h.project.activeKind(); },
            [](ProjectHandle& h, const std::string& kind) { h.project.activate(kind); },
            "The active robot's kind (variplan.robots()); setting it switches robots, every case kept.")
        .def_property(
            "intervals", [](const ProjectHandle& h) { return h.project.active().intervals(); },
            [](ProjectHandle& h, int n) {
                // The documents' own range for every robot's "intervals".
                if (n < 2 || n > 100000) raiseError("intervals: must be between 2 and 100000 (got " + std::to_string(n) + ")");
                h.project.active().setIntervals(n);
            },
            "The active robot's planning intervals N (the arm's joint-space plan).")
        .def_property_readonly("title", [](const ProjectHandle& h) { return h.project.active().title(); })
        .def_property_readonly("case_name", [](const ProjectHandle& h) { return activeCaseName(h.project); })
        .def_property_readonly("force_unit", [](const ProjectHandle& h) { return h.project.active().forceUnit(); })
        .def_property_readonly("has_ik_path", [](const ProjectHandle& h) { return hasIkPath(h.project); },
                               "True for a robot planned along the IK path it solves first (the serial arm).")
        .def(
            "get", [](const ProjectHandle& h, const std::string& key) { return toPython(fieldAt(projectToJson(h.project), key)); },
            py::arg("key"), "The field at a document key ('planar-pkm.robot.L', 'serial-arm.robot.links[1].length').")
        .def("__getitem__", [](const ProjectHandle& h, const std::string& key) { return toPython(fieldAt(projectToJson(h.project), key)); })
        .def("set", &setField, py::arg("key"), py::arg("value"),
             "Sets one field; raises variplan.Error (project unchanged) when the value is of the wrong type, the key "
             "is unknown or the value breaks that field's rule.")
        .def("__setitem__", &setField)
        .def(
            "validate",
            [](const ProjectHandle& h) {
                std::vector<std::pair<std::string, std::string>> issues;
                const ValidationReport report = validateProject(h.project);
                for (const FieldIssue& i : report.issues()) issues.emplace_back(i.key, i.message);
                return issues;
            },
            "Every problem of the active robot's sections and the planner: (key, message) pairs; empty when valid "
            "(another robot's sections are checked when it is made active, and each field when it is set).")
        .def("__repr__", [](const ProjectHandle& h) {
            return "<variplan.Project '" + h.project.name + "': " + h.project.active().title() + ", " + activeCaseName(h.project) + ">";
        });

    m.def("load", &loadHandle, py::arg("name_or_file"), "Project.load: a project file, a single-robot file or a built-in name.");
}

}  // namespace variplan::python
