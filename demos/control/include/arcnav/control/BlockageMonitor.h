#ifndef ARCNAV_CONTROL_BLOCKAGEMONITOR_H
#define ARCNAV_CONTROL_BLOCKAGEMONITOR_H

#include "arcnav/control/PathFollower.h"

#include <string>
#include <vector>

namespace arcnav
{
    namespace control
    {
        /** \brief What the navigation loop should do after a control step. */
        enum class NavigationAction
        {
            Continue, ///< drive on (or keep turning)
            Wait,     ///< blocked: hold still and wait for the way to clear
            Replan,   ///< blocked for longer than the timeout: plan again on the updated map
            Done      ///< the goal is reached
        };

        /** \brief Name of an action, for logs. */
        const char *toString(NavigationAction action);

        /** \brief The stop-wait-replan rule in one place: a follower reporting Blocked starts a wait; a wait longer
            than waitTimeout asks for a replan (once per blockage); every change is logged with its time. */
        class BlockageMonitor
        {
        public:
            /** \brief \a waitTimeout in seconds. */
            explicit BlockageMonitor(double waitTimeout = 5.0) : waitTimeout_(waitTimeout)
            {
            }

            /** \brief Feeds the follower's status at time \a t [s]; returns what to do. */
            NavigationAction update(double t, FollowStatus status);

            /** \brief Call after replanning: the next Blocked starts a new wait. */
            void resetAfterReplan();

            /** \brief Number of waits started. */
            int waits() const
            {
                return waits_;
            }
            /** \brief Number of replans requested. */
            int replans() const
            {
                return replans_;
            }
            /** \brief The decisions, one line each ("12.35 s: blocked, waiting (timeout 5 s)"). */
            const std::vector<std::string> &log() const
            {
                return log_;
            }

        private:
            double waitTimeout_;
            bool blocked_ = false;
            bool replanRequested_ = false;
            double blockedSince_ = 0.0;
            int waits_ = 0;
            int replans_ = 0;
            std::vector<std::string> log_;
        };
    } // namespace control
} // namespace arcnav

#endif
