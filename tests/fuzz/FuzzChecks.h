#pragma once
// What the fuzz targets share: which errors are a clean rejection, and the save-and-load-again check.

#include "FuzzTargets.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <exception>
#include <optional>
#include <string>
#include <string_view>

namespace variplan {
struct Project;
}

namespace variplan::fuzz {

/// Is `error` one a user is shown for bad input (ScenarioError, FileFormatError, JsonFieldError,
/// std::invalid_argument, cli::CliError)?
bool isCleanRejection(const std::exception_ptr& error);

/// Runs `load`; true when it returned, false when it threw a clean rejection. Any other exception
/// propagates: to libFuzzer that is a crash, to the regression test a failure.
template <class Load>
bool accepts(const Load& load)
{
    try {
        load();
        return true;
    } catch (...) {
        if (isCleanRejection(std::current_exception())) return false;
        throw;
    }
}

/// The input as a JSON object, or nothing (not JSON, not an object: Qt's parser, not ours).
std::optional<QJsonObject> jsonObjectOf(std::string_view input);

/// Saved again (`write`), the document loads again (`read`) and saves to the same JSON: a file the
/// program wrote can always be opened, and nothing changes on a save-load cycle.
template <class Document, class Write, class Read>
void checkSavesAndLoadsAgain(const char* what, const Document& document, Write write, Read read)
{
    const QJsonObject saved = write(document);
    Document again;
    try {
        again = read(saved);
    } catch (const std::exception& e) {
        throw PropertyViolation(std::string(what) + " saved by the program does not load again: " + e.what() + "\n" +
                                QJsonDocument(saved).toJson().toStdString());
    }
    const QJsonObject resaved = write(again);
    if (resaved != saved)
        throw PropertyViolation(std::string(what) + " changes on a save-load cycle:\n" + QJsonDocument(saved).toJson().toStdString() +
                                "\nbecame\n" + QJsonDocument(resaved).toJson().toStdString());
}

/// The input as a document of one JSON format: parsed, read by `read`, and checked to save and
/// load again unchanged; nothing when it is not a JSON object or `read` rejects it cleanly.
template <class Document, class Write, class Read>
std::optional<Document> acceptedDocument(const char* what, std::string_view input, Write write, Read read)
{
    const std::optional<QJsonObject> json = jsonObjectOf(input);
    if (!json) return std::nullopt;
    Document document;
    if (!accepts([&] { document = read(*json); })) return std::nullopt;
    checkSavesAndLoadsAgain(what, document, write, read);
    return document;
}

/// A PKM or hexapod project's kinematic initial solution (seed 001 Fig. 7: the work every plan
/// starts with) evaluates to a finite, positive travel time with N + 1 samples and writes its plan
/// CSV; skipped above 1000 intervals (time per input). False when the planner rejects the case.
bool checkInitialSolution(const Project& project, int intervals);

}  // namespace variplan::fuzz
