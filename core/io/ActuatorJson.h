#pragma once
// The "actuator" (ballscrew and motor, Khoukhi et al. 2005, eq. 34-39) and "friction" (eq. 42-44) objects that the
// planar PKM's and the hexapod's scenario files share: the same fields under the same keys, read and
// written in one place.

#include "io/JsonReader.h"
#include "model/PlanarPkm.h"

#include <QJsonObject>

namespace variplan {

/// Reads `robot.actuator` (optional: missing fields keep `actuator`'s values); unknown keys are errors.
void readActuator(const JsonReader& robot, BallscrewActuator& actuator);
/// Reads `robot.friction` the same way.
void readFriction(const JsonReader& robot, PrismaticFriction& friction);
QJsonObject actuatorToJson(const BallscrewActuator& actuator);
QJsonObject frictionToJson(const PrismaticFriction& friction);

}  // namespace variplan
