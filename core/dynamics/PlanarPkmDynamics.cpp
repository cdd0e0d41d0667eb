#include "dynamics/PlanarPkmDynamics.h"

#include "dynamics/PlanarPkmDynamicsT.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace variplan {

using namespace planar_pkm_detail;

Eigen::Matrix2d planarPkmMassMatrix(const PlanarPkm& pkm, const Point2& x)
{
    return massMatrix(pkm, legTerms<double>(pkm, x));
}

Eigen::Matrix2d planarPkmMassMatrixDerivative(const PlanarPkm& pkm, const Point2& x)
{
    return massMatrixDerivative(pkm, legTerms<double>(pkm, x));
}

Eigen::Vector2d planarPkmCoriolis(const PlanarPkm& pkm, const Point2& x, const Eigen::Vector2d& xd)
{
    return coriolis(pkm, legTerms<double>(pkm, x), xd);
}

Eigen::Vector2d planarPkmGravity(const PlanarPkm& pkm, const Point2& x)
{
    return gravity(pkm, legTerms<double>(pkm, x));
}

CartesianDynamics pkmDynamics(const PlanarPkm& pkm, const Point2& x, const Eigen::Vector2d& xd)
{
    const LegTerms<double> t = legTerms<double>(pkm, x);
    return {massMatrix(pkm, t), coriolis(pkm, t, xd), gravity(pkm, t)};
}

double planarPkmKineticEnergy(const PlanarPkm& pkm, const Point2& x, const Eigen::Vector2d& xd)
{
    return 0.5 * xd.dot(planarPkmMassMatrix(pkm, x) * xd);
}

double planarPkmPotentialEnergy(const PlanarPkm& pkm, const Point2& x)
{
    const LegTerms<double> t = legTerms<double>(pkm, x);
    double v = pkm.endEffectorMass * x.y();
    for (int i = 0; i < 2; ++i) {
        const double yi = x.y() + t.s[i];
        v += pkm.sliderMass * yi + pkm.legMass * 0.5 * (x.y() + yi);
    }
    return pkm.gravity * v;
}

Eigen::Vector2d planarPkmDissipativeForces(const PlanarPkm& pkm, const Eigen::Vector2d& ldot)
{
    return dissipative<double>(pkm, ldot);
}

Eigen::Vector2d planarPkmActuatorForces(const PlanarPkm& pkm, const Point2& x, const Eigen::Vector2d& xd,
                                  const Eigen::Vector2d& xdd)
{
    return actuatorForces<double>(pkm, x, xd, xdd);
}

Eigen::Vector2d planarPkmAcceleration(const PlanarPkm& pkm, const Point2& x, const Eigen::Vector2d& xd,
                                const Eigen::Vector2d& tau)
{
    const LegTerms<double> t = legTerms<double>(pkm, x);
    const Eigen::Matrix2d jinv = inverseJacobian(t);
    const Eigen::Vector2d net =
        jinv.transpose() * (tau - dissipative<double>(pkm, jinv * xd)) - coriolis(pkm, t, xd) - gravity(pkm, t);
    return massMatrix(pkm, t).ldlt().solve(net);
}

}  // namespace variplan
