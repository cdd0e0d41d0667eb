#include "io/PlanCsv.h"

#include "io/CsvNumber.h"
#include "io/FileIo.h"

#include <limits>

namespace variplan {

std::string planCsvText(const PkmTimeEnergyProblem& problem, const Eigen::VectorXd& z)
{
    std::string out = "k,t,h,x,y,vx,vy,ax,ay,tau1,tau2,energy,slider1,slider2,manipulability\n";
    const auto samples = problem.samples(z);
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const PlannedSample& s = samples[k];
        const auto sliders = sliderPositions(problem.pkm(), s.p);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        out += std::to_string(k);
        for (double v : {s.t, s.h, s.p.x(), s.p.y(), s.w.x(), s.w.y(), s.v.x(), s.v.y(), s.tau.x(), s.tau.y(), s.energy,
                         sliders ? (*sliders)[0] : nan, sliders ? (*sliders)[1] : nan,
                         pkmManipulability(problem.pkm(), s.p)})
            out += ',' + formatDouble(v);
        out += '\n';
    }
    return out;
}

void writePlanCsv(const std::string& fileName, const PkmTimeEnergyProblem& problem, const Eigen::VectorXd& z)
{
    writeFileAtomically(fileName, planCsvText(problem, z));
}

}  // namespace variplan
