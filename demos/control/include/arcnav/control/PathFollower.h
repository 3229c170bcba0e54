#ifndef ARCNAV_CONTROL_PATHFOLLOWER_H
#define ARCNAV_CONTROL_PATHFOLLOWER_H

#include "arcnav/control/Path.h"

#include <string>

namespace arcnav
{
    namespace control
    {
        /** \brief A velocity command for a differential-drive base (geometry_msgs/Twist, planar part). */
        struct VelocityCommand
        {
            double v = 0.0; ///< forward speed [m/s]
            double w = 0.0; ///< yaw rate [rad/s]
        };

        /** \brief What the follower is doing. */
        enum class FollowStatus
        {
            NoPath,            ///< no path set: zero command
            Following,         ///< driving along the path
            RotatingToHeading, ///< turning on the spot towards the path or the goal heading
            Blocked,           ///< an obstacle is within the collision horizon ahead: zero command
            GoalReached        ///< within the goal tolerance (and heading): zero command
        };

        /** \brief Name of a status, for logs. */
        const char *toString(FollowStatus status);

        /** \brief One control step's result, with the quantities that decided it (for logging). */
        struct FollowResult
        {
            VelocityCommand command;                                ///< what to send to the base
            FollowStatus status = FollowStatus::NoPath;             ///< what the follower is doing
            Eigen::Vector2d carrot_world = Eigen::Vector2d::Zero(); ///< the lookahead point [m]
            double lookahead = 0.0;                                 ///< lookahead distance used [m]
            double curvature = 0.0;                                 ///< of the arc to the carrot [1/m]
            double clearance = 0.0;                                 ///< smallest clearance seen ahead [m]
            double remaining = 0.0;                                 ///< path length left to the goal [m]
            std::string reason;                                     ///< which limit set the speed
        };

        /** \brief The one interface of a path follower (Nav2's controller plugin): set a path, then call
            computeVelocity at the control rate with the current pose and velocity. */
        class PathFollower
        {
        public:
            virtual ~PathFollower() = default;
            /** \brief Replaces the path (at least one pose; one pose means "go there"). */
            virtual void setPath(const Path &path) = 0;
            /** \brief One control step: \a pose in the path's frame, \a velocity the current one, \a dt since the
                last call [s] (for acceleration limits). */
            virtual FollowResult computeVelocity(const Pose2D &pose, const VelocityCommand &velocity, double dt) = 0;
        };
    } // namespace control
} // namespace arcnav

#endif
