#include "FuzzChecks.h"

#include "cli/CliError.h"
#include "io/JsonReader.h"
#include "io/PathCsv.h"
#include "project/Project.h"
#include "io/ArmScenario.h"
#include "run/ProjectRuns.h"

#include <cmath>

namespace variplan::fuzz {

bool isCleanRejection(const std::exception_ptr& error)
{
    try {
        std::rethrow_exception(error);
    } catch (const ScenarioError&) {
        return true;
    } catch (const FileFormatError&) {
        return true;
    } catch (const JsonFieldError&) {
        return true;
    } catch (const std::invalid_argument&) {
        return true;
    } catch (const cli::CliError&) {
        return true;
    } catch (...) {
        return false;
    }
}

std::optional<QJsonObject> jsonObjectOf(std::string_view input)
{
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray(input.data(), static_cast<qsizetype>(input.size())), &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject()) return std::nullopt;
    return doc.object();
}

bool checkInitialSolution(const Project& project, int intervals)
{
    if (intervals > 1000) return true;
    PlanRun initial;
    if (!accepts([&] { initial = initialSolutionRun(project); })) return false;
    if (!std::isfinite(initial.travelTime) || !(initial.travelTime > 0))
        throw PropertyViolation("an accepted planning case's initial solution has travel time " + std::to_string(initial.travelTime));
    if (initial.samples.size() != static_cast<std::size_t>(intervals) + 1)
        throw PropertyViolation("the initial solution has " + std::to_string(initial.samples.size()) + " samples for " +
                                std::to_string(intervals) + " intervals");
    (void)planCsvText(project, initial);
    return true;
}

}  // namespace variplan::fuzz
