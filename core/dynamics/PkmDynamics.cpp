#include "dynamics/PkmDynamics.h"

#include "dynamics/PkmDynamicsT.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace variplan {

using namespace pkm_detail;

Eigen::Matrix2d pkmMassMatrix(const PlanarPkm& pkm, const Point2& x)
{
    return massMatrix(pkm, legTerms<double>(pkm, x));
}

Eigen::Matrix2d pkmMassMatrixDerivative(const PlanarPkm& pkm, const Point2& x)
{
    return massMatrixDerivative(pkm, legTerms<double>(pkm, x));
}

Eigen::Vector2d pkmCoriolis(const PlanarPkm& pkm, const Point2& x, const Eigen::Vector2d& xd)
{
    return coriolis(pkm, legTerms<double>(pkm, x), xd);
}

Eigen::Vector2d pkmGravity(const PlanarPkm& pkm, const Point2& x)
{
    return gravity(pkm, legTerms<double>(pkm, x));
}

CartesianDynamics pkmDynamics(const PlanarPkm& pkm, const Point2& x, const Eigen::Vector2d& xd)
{
    const LegTerms<double> t = legTerms<double>(pkm, x);
    return {massMatrix(pkm, t), coriolis(pkm, t, xd), gravity(pkm, t)};
}

double pkmKineticEnergy(const PlanarPkm& pkm, const Point2& x, const Eigen::Vector2d& xd)
{
    return 0.5 * xd.dot(pkmMassMatrix(pkm, x) * xd);
}

double pkmPotentialEnergy(const PlanarPkm& pkm, const Point2& x)
{
    const LegTerms<double> t = legTerms<double>(pkm, x);
    double v = pkm.endEffectorMass * x.y();
    for (int i = 0; i < 2; ++i) {
        const double yi = x.y() + t.s[i];
        v += pkm.sliderMass * yi + pkm.legMass * 0.5 * (x.y() + yi);
    }
    return pkm.gravity * v;
}

Eigen::Vector2d pkmDissipativeForces(const PlanarPkm& pkm, const Eigen::Vector2d& ldot)
{
    return dissipative<double>(pkm, ldot);
}

Eigen::Vector2d pkmActuatorForces(const PlanarPkm& pkm, const Point2& x, const Eigen::Vector2d& xd,
                                  const Eigen::Vector2d& xdd)
{
    return actuatorForces<double>(pkm, x, xd, xdd);
}

Eigen::Vector2d pkmAcceleration(const PlanarPkm& pkm, const Point2& x, const Eigen::Vector2d& xd,
                                const Eigen::Vector2d& tau)
{
    const LegTerms<double> t = legTerms<double>(pkm, x);
    const Eigen::Matrix2d jinv = inverseJacobian(t);
    const Eigen::Vector2d net =
        jinv.transpose() * (tau - dissipative<double>(pkm, jinv * xd)) - coriolis(pkm, t, xd) - gravity(pkm, t);
    return massMatrix(pkm, t).ldlt().solve(net);
}

}  // namespace variplan
