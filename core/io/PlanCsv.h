#pragma once
// Planned trajectory CSV, one row per sample k = 0..N, SI units, shortest round-trip doubles:
// k,t,h,x,y,vx,vy,ax,ay,tau1,tau2,cost,power,work,slider1,slider2,manipulability
// cost: the weighted time-energy cost up to t_k (not joules; 0 on row 0, the printed cost on row N);
// power: W, tau . actuator velocity;
// work: J, actuator work so far (int |power| dt).
// (h, ax, ay are 0 on the last row; its forces are those that hold the EE at rest there).
// For the serial arm, planned in joint space:
// k,t,h,q1..qn,qd1..qdn,qdd1..qddn,tau1..taun,cost,power,work,x,y   (rad, rad/s, rad/s^2, N m; x, y = FK, m)
// For the Gough-Stewart platform, planned in pose coordinates (m, rad; roll-pitch-yaw, GoughStewart.h):
// k,t,h,x,y,z,roll,pitch,yaw,vx,vy,vz,roll_d,pitch_d,yaw_d,wx,wy,wz,ax,ay,az,roll_dd,pitch_dd,yaw_dd,
//   l1..l6,f1..f6,cost,power,work,phi,theta,psi,det_ratio
// (w: angular velocity in the base frame, rad/s; l: leg lengths, m; f: leg forces, N; phi, theta, psi:
// the paper's ZYZ angles of the same orientation; det_ratio: det J^-1 relative to the home pose's).

#include "model/GoughStewart.h"
#include "model/SerialArm.h"
#include "planning/TimeEnergyProblem.h"

#include <string>

namespace variplan {

/// The planar PKM's plan (its EE coordinates, slider positions and manipulability from `pkm`).
std::string planarPkmPlanCsvText(const TimeEnergyProblem& problem, const PlanarPkm& pkm, const Eigen::VectorXd& z);

std::string jointPlanCsvText(const TimeEnergyProblem& problem, const SerialArm& arm, const Eigen::VectorXd& z);
/// The same columns from samples (the arm timed along its path: one sample per path point).
std::string jointPlanCsvText(const std::vector<PlannedSample>& samples, const SerialArm& arm);

std::string hexapodPlanCsvText(const TimeEnergyProblem& problem, const GoughStewart& hexapod, const Eigen::VectorXd& z);

}  // namespace variplan
