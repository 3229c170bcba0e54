/*********************************************************************
 * Software License Agreement (BSD License)
 *
 *  Copyright (c) 2026, ARC Nav authors
 *  All rights reserved.
 *
 *  Redistribution and use in source and binary forms, with or without
 *  modification, are permitted provided that the following conditions
 *  are met:
 *
 *   * Redistributions of source code must retain the above copyright
 *     notice, this list of conditions and the following disclaimer.
 *   * Redistributions in binary form must reproduce the above
 *     copyright notice, this list of conditions and the following
 *     disclaimer in the documentation and/or other materials provided
 *     with the distribution.
 *   * Neither the name of the copyright holder nor the names of its
 *     contributors may be used to endorse or promote products derived
 *     from this software without specific prior written permission.
 *
 *  THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS
 *  "AS IS" AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT
 *  LIMITED TO, THE IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS
 *  FOR A PARTICULAR PURPOSE ARE DISCLAIMED. IN NO EVENT SHALL THE
 *  COPYRIGHT OWNER OR CONTRIBUTORS BE LIABLE FOR ANY DIRECT, INDIRECT,
 *  INCIDENTAL, SPECIAL, EXEMPLARY, OR CONSEQUENTIAL DAMAGES (INCLUDING,
 *  BUT NOT LIMITED TO, PROCUREMENT OF SUBSTITUTE GOODS OR SERVICES;
 *  LOSS OF USE, DATA, OR PROFITS; OR BUSINESS INTERRUPTION) HOWEVER
 *  CAUSED AND ON ANY THEORY OF LIABILITY, WHETHER IN CONTRACT, STRICT
 *  LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE) ARISING IN
 *  ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE
 *  POSSIBILITY OF SUCH DAMAGE.
 *********************************************************************/

/* Authors: ARC Nav authors */

/**
 * \file PathSmoother.h
 * \brief Sparse least-squares path smoother (solved with CHOLMOD) whose result is re-validated with the exact
 *        checker; any invalid stretch falls back to the planner's path, so it never returns an invalid path.
 */
#ifndef ARCNAV_SMOOTHER_PATH_SMOOTHER_
#define ARCNAV_SMOOTHER_PATH_SMOOTHER_

#include "arcnav/common/Path.h"

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <vector>

namespace arcnav::smoother
{

    /** \brief The smoother's parameters; every one has a documented default (see doc/stack.md, "Smoothing"). */
    struct SmootherOptions
    {
        double smoothness_weight{1.0}; ///< weight of the second-difference (curvature) term
        double obstacle_weight{0.5};   ///< weight of the pull away from obstacles
        double anchor_weight{0.05};    ///< weight tying each point to the planner's path
        double clearance_target{0.4};  ///< [m] obstacles closer than this push the path away
        int iterations{5};             ///< Gauss-Newton-style relinearisations
        double max_step{0.0};          ///< [m] resampling step before smoothing, 0 = keep the planner's points
    };

    /** \brief What smooth() produced. */
    struct SmoothResult
    {
        /// Always a valid path given a valid input: smoothed where valid, planner's elsewhere. Same endpoints; when it
        /// smooths, repeated points are dropped and with max_step > 0 the resampled points kept, so the size may
        /// differ.
        Polyline3 path;
        std::size_t stretches_reverted{0}; ///< stretches that failed the exact check and fell back
        double curvature_before{0.0};      ///< sum of squared turning angles, before smoothing
        double curvature_after{0.0};       ///< sum of squared turning angles, after smoothing
        /// Segments of the input the validator rejects; they are kept unchanged and the result is then NOT valid there.
        std::size_t input_invalid_segments{0};
    };

    /** \brief The shape of a path measured on a uniform resampling, so that paths with different point spacings
     * (the planner's few vertices, the smoother's dense points) compare. */
    struct PathShape
    {
        double length{0.0};        ///< [m]
        double total_turning{0.0}; ///< sum of |turning angle| [rad]
        double max_curvature{0.0}; ///< largest turning angle / step [1/m] (a corner of the planner's path shows up as
                                   ///< angle / step)
        double squared_curvature{0.0}; ///< integral of curvature^2 over the length, sum (angle / step)^2 * step [1/m]
    };

    /** \brief PathShape of \e path resampled every \e step metres along its length (step > 0, else
     * std::invalid_argument). Paths shorter than two steps have no turning. */
    PathShape measureShape(const Polyline3 &path, double step = 0.1);

    /** distance(p, gradient): distance [m] from p to the nearest obstacle (e.g. the distance field), and its gradient
     * if gradient != nullptr. */
    using DistanceFunction = std::function<double(const Eigen::Vector3d &, Eigen::Vector3d *)>;

    /** segmentValid(a, b): the exact checker's verdict on the straight motion a -> b. */
    using SegmentValidator = std::function<bool(const Eigen::Vector3d &, const Eigen::Vector3d &)>;

    /**
     * \brief Smooths a planner's path by sparse least squares and re-validates the result.
     *
     * Endpoints stay fixed. The interior points (x, y, z; or x, y when every z is equal, so a ground path keeps its
     * height) minimise
     *
     *     ws^2 sum |p[i-1] - 2 p[i] + p[i+1]|^2 + wa^2 sum |p[i] - q[i]|^2 + wo^2 sum_{d(p) < c} (c - d(p))^2
     *
     * where q is the planner's path, relinearised \c iterations times; each normal-equation system is solved with
     * CHOLMOD. Every segment of the result is checked with the validator; invalid stretches revert to the planner's
     * points (re-checking the joins) and the rest is smoothed again with them pinned. See doc/stack.md, "Smoothing".
     */
    class PathSmoother
    {
    public:
        /** \throws std::invalid_argument naming the field when an option is out of range (negative weights etc.). */
        explicit PathSmoother(SmootherOptions options = {});

        /** \brief Smooths \e path; see the class comment. Never returns an invalid path given a valid input. */
        SmoothResult smooth(const Polyline3 &path, const DistanceFunction &distance,
                            const SegmentValidator &segmentValid) const;

        /** \brief The options this smoother was built with. */
        const SmootherOptions &options() const
        {
            return options_;
        }

    private:
        SmootherOptions options_;
    };

} // namespace arcnav::smoother

#endif
