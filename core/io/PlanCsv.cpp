#include "io/PlanCsv.h"

#include "io/CsvNumber.h"
#include "io/FileIo.h"
#include "model/Kinematics.h"

#include <limits>

namespace variplan {

std::string planarPkmPlanCsvText(const TimeEnergyProblem& problem, const PlanarPkm& pkm, const Eigen::VectorXd& z)
{
    std::string out = "k,t,h,x,y,vx,vy,ax,ay,tau1,tau2,cost,power,work,slider1,slider2,manipulability\n";
    const auto samples = problem.samples(z);
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const PlannedSample& s = samples[k];
        const auto sliders = sliderPositions(pkm, s.p);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        out += std::to_string(k);
        for (double v : {s.t, s.h, s.p.x(), s.p.y(), s.w.x(), s.w.y(), s.v.x(), s.v.y(), s.tau.x(), s.tau.y(), s.cost, s.power, s.work,
                         sliders ? (*sliders)[0] : nan, sliders ? (*sliders)[1] : nan,
                         planarPkmManipulability(pkm, s.p)})
            out += ',' + formatDouble(v);
        out += '\n';
    }
    return out;
}

std::string jointPlanCsvText(const TimeEnergyProblem& problem, const SerialArm& arm, const Eigen::VectorXd& z)
{
    return jointPlanCsvText(problem.samples(z), arm);
}

std::string jointPlanCsvText(const std::vector<PlannedSample>& samples, const SerialArm& arm)
{
    const int n = arm.dof();
    std::string out = "k,t,h";
    for (const char* prefix : {"q", "qd", "qdd", "tau"})
        for (int i = 1; i <= n; ++i) {
            out += ',';
            out += prefix;
            out += std::to_string(i);
        }
    out += ",cost,power,work,x,y\n";
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const PlannedSample& s = samples[k];
        out += std::to_string(k) + ',' + formatDouble(s.t) + ',' + formatDouble(s.h);
        for (const Eigen::VectorXd* column : {&s.p, &s.w, &s.v, &s.tau})
            for (int i = 0; i < n; ++i) out += ',' + formatDouble((*column)[i]);
        const Point2 x = forwardKinematics(arm, s.p);
        out += ',' + formatDouble(s.cost) + ',' + formatDouble(s.power) + ',' + formatDouble(s.work) + ',' + formatDouble(x.x()) + ',' + formatDouble(x.y()) + '\n';
    }
    return out;
}

std::string hexapodPlanCsvText(const TimeEnergyProblem& problem, const GoughStewart& hexapod, const Eigen::VectorXd& z)
{
    std::string out = "k,t,h,x,y,z,roll,pitch,yaw,vx,vy,vz,roll_d,pitch_d,yaw_d,wx,wy,wz,ax,ay,az,roll_dd,pitch_dd,yaw_dd";
    for (const char* prefix : {"l", "f"})
        for (int i = 1; i <= 6; ++i) out += std::string(",") + prefix + std::to_string(i);
    out += ",cost,power,work,phi,theta,psi,det_ratio\n";
    const auto samples = problem.samples(z);
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const PlannedSample& s = samples[k];
        const Vector6d pose(s.p);
        out += std::to_string(k) + ',' + formatDouble(s.t) + ',' + formatDouble(s.h);
        const Eigen::Vector3d omega = angularVelocityMap(pose.tail<3>()) * s.w.tail<3>();
        const Vector6d legs = legLengths(hexapod, pose);
        const Eigen::Vector3d zyz = zyzFromRotation(rotationFromRollPitchYaw(pose.tail<3>()));
        for (const Eigen::VectorXd& column : {s.p, s.w, Eigen::VectorXd(omega), s.v, Eigen::VectorXd(legs), s.tau})
            for (Eigen::Index i = 0; i < column.size(); ++i) out += ',' + formatDouble(column[i]);
        for (double v : {s.cost, s.power, s.work, zyz[0], zyz[1], zyz[2], singularityMeasures(hexapod, pose).relativeDeterminant})
            out += ',' + formatDouble(v);
        out += '\n';
    }
    return out;
}

}  // namespace variplan
