// variplan-cli: headless front end of the VariPlan core.
//   variplan-cli solve SCENARIO [--method adaptive-gain|newton] [--threads N] [--out FILE] ...
//   variplan-cli plan seed001-line|seed001-passage [--solver al|interior-point|ipopt] [--out FILE] ...
//   variplan-cli study iota|ee-mass|leg-mass|slider-mass SCENARIO [--values LIST] [--threads N]
//   variplan-cli reproduce table1|table2|table3|seed001-table2
//   variplan-cli scenarios                       (list the built-in scenarios)
//   variplan-cli export-scenario NAME FILE       (write a built-in scenario as an editable file)
// Exit status (cli/ExitStatus.h): 0 success, 1 the solve failed, 2 bad usage or input (the message
// names the flag, field or line), 3 cancelled by Ctrl+C.

#include "cli/CliError.h"
#include "cli/CommandLine.h"
#include "io/FileIo.h"
#include "io/ArmScenario.h"

#include <QCoreApplication>
#include <iostream>

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName("variplan-cli");
    QCoreApplication::setApplicationVersion(VARIPLAN_VERSION);
    try {
        return variplan::cli::runCommandLine(app.arguments());
    } catch (const variplan::cli::CliError& e) {
        std::cerr << "variplan-cli: " << e.what() << "\n";
        return 2;
    } catch (const variplan::ScenarioError& e) {
        std::cerr << "variplan-cli: " << e.what() << "\n";
        return 2;
    } catch (const variplan::FileFormatError& e) {
        std::cerr << "variplan-cli: " << e.what() << "\n";
        return 2;
    } catch (const std::invalid_argument& e) {
        std::cerr << "variplan-cli: invalid input: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "variplan-cli: error: " << e.what() << "\n";
        return 1;
    }
}
