#include "io/ActuatorJson.h"

namespace variplan {

void readActuator(const JsonReader& robot, BallscrewActuator& actuator)
{
    const JsonReader a = robot.objectOrEmpty("actuator");
    actuator.enabled = a.boolean("enabled", actuator.enabled);
    actuator.pitch = a.number("pitch", actuator.pitch);
    actuator.gearRatio = a.number("gear_ratio", actuator.gearRatio);
    actuator.screwInertia = a.number("screw_inertia", actuator.screwInertia);
    actuator.motorInertia = a.number("motor_inertia", actuator.motorInertia);
    actuator.screwDamping = a.number("screw_damping", actuator.screwDamping);
    actuator.motorDamping = a.number("motor_damping", actuator.motorDamping);
    a.rejectUnknownKeys();
}

void readFriction(const JsonReader& robot, PrismaticFriction& friction)
{
    const JsonReader f = robot.objectOrEmpty("friction");
    friction.enabled = f.boolean("enabled", friction.enabled);
    friction.viscous = f.number("viscous", friction.viscous);
    friction.coulomb = f.number("coulomb", friction.coulomb);
    friction.smoothing = f.number("smoothing", friction.smoothing);
    f.rejectUnknownKeys();
}

QJsonObject actuatorToJson(const BallscrewActuator& a)
{
    return QJsonObject{{"enabled", a.enabled},          {"pitch", a.pitch},
                       {"gear_ratio", a.gearRatio},     {"screw_inertia", a.screwInertia},
                       {"motor_inertia", a.motorInertia}, {"screw_damping", a.screwDamping},
                       {"motor_damping", a.motorDamping}};
}

QJsonObject frictionToJson(const PrismaticFriction& f)
{
    return QJsonObject{{"enabled", f.enabled}, {"viscous", f.viscous}, {"coulomb", f.coulomb}, {"smoothing", f.smoothing}};
}

}  // namespace variplan
