#include "arcnav/control/BlockageMonitor.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace arcnav
{
    namespace control
    {
        namespace
        {
            std::string stamp(double t, const char *what, double value)
            {
                char buffer[160];
                std::snprintf(buffer, sizeof(buffer), "%.2f s: %s %.2f s", t, what, value);
                return buffer;
            }
        } // namespace

        const char *toString(NavigationAction action)
        {
            switch (action)
            {
                case NavigationAction::Continue:
                    return "continue";
                case NavigationAction::Wait:
                    return "wait";
                case NavigationAction::Replan:
                    return "replan";
                case NavigationAction::Done:
                    return "done";
            }
            return "?";
        }

        BlockageMonitor::BlockageMonitor(double waitTimeout, double resumeDelay)
            : waitTimeout_(waitTimeout), resumeDelay_(resumeDelay)
        {
            if (!std::isfinite(waitTimeout) || waitTimeout < 0.0)
                throw std::invalid_argument("BlockageMonitor: waitTimeout must be a finite number >= 0 [s], got " +
                                            std::to_string(waitTimeout));
            if (!std::isfinite(resumeDelay) || resumeDelay < 0.0)
                throw std::invalid_argument("BlockageMonitor: resumeDelay must be a finite number >= 0 [s], got " +
                                            std::to_string(resumeDelay));
        }

        NavigationAction BlockageMonitor::update(double t, FollowStatus status)
        {
            if (status == FollowStatus::GoalReached)
                return NavigationAction::Done;
            if (status != FollowStatus::Blocked)
            {
                if (!blocked_)
                    return NavigationAction::Continue;
                if (clearSince_ < 0.0)
                    clearSince_ = t;
                if (t - clearSince_ + 1e-9 < resumeDelay_)
                    return NavigationAction::Wait; // clear, but not for long enough yet: hold still
                log_.push_back(stamp(t, "path clear again after waiting", t - blockedSince_));
                blocked_ = false;
                replanRequested_ = false;
                clearSince_ = -1.0;
                return NavigationAction::Continue;
            }
            clearSince_ = -1.0;
            if (!blocked_)
            {
                blocked_ = true;
                blockedSince_ = t;
                ++waits_;
                log_.push_back(stamp(t, "blocked ahead, waiting up to", waitTimeout_));
            }
            if (!replanRequested_ && t - blockedSince_ >= waitTimeout_)
            {
                replanRequested_ = true;
                ++replans_;
                log_.push_back(stamp(t, "still blocked, replanning after waiting", t - blockedSince_));
                return NavigationAction::Replan;
            }
            return NavigationAction::Wait;
        }

        void BlockageMonitor::resetAfterReplan()
        {
            blocked_ = false;
            replanRequested_ = false;
            clearSince_ = -1.0;
        }
    } // namespace control
} // namespace arcnav
