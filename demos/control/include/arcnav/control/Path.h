#ifndef ARCNAV_CONTROL_PATH_H
#define ARCNAV_CONTROL_PATH_H

#include <Eigen/Core>

#include <vector>

namespace arcnav
{
    namespace control
    {
        /** \brief A planar pose in the world (map/odom) frame. */
        struct Pose2D
        {
            double x = 0.0;   ///< [m]
            double y = 0.0;   ///< [m]
            double yaw = 0.0; ///< [rad]
        };

        /** \brief A path as a polyline of poses (yaw used only at the goal, for the final heading). */
        using Path = std::vector<Pose2D>;

        /** \brief Total length of the polyline [m]. */
        double pathLength(const Path &path);

        /** \brief A point on the path, found by projection or by walking along it. */
        struct PathPoint
        {
            Eigen::Vector2d p_world = Eigen::Vector2d::Zero(); ///< [m]
            std::size_t segment = 0;                           ///< index of the segment's first vertex
            double fraction = 0.0;                             ///< position along that segment in [0, 1]
            double distanceAlong = 0.0;                        ///< arc length from the path start [m]
        };

        /** \brief The point of segments [fromSegment, toSegment) closest to \a p_world. */
        PathPoint closestPoint(const Path &path, const Eigen::Vector2d &p_world, std::size_t fromSegment,
                               std::size_t toSegment);

        /** \brief The first point after \a from whose distance to \a center_world is at least \a radius (the
            intersection of the path with the circle), or the path's end when the path stays inside. */
        PathPoint firstPointOutside(const Path &path, const PathPoint &from, const Eigen::Vector2d &center_world,
                                    double radius);
    } // namespace control
} // namespace arcnav

#endif
