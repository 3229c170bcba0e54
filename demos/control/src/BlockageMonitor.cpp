#include "arcnav/control/BlockageMonitor.h"

#include <cstdio>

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

        NavigationAction BlockageMonitor::update(double t, FollowStatus status)
        {
            if (status == FollowStatus::GoalReached)
                return NavigationAction::Done;
            if (status != FollowStatus::Blocked)
            {
                if (blocked_)
                    log_.push_back(stamp(t, "path clear again after waiting", t - blockedSince_));
                blocked_ = false;
                replanRequested_ = false;
                return NavigationAction::Continue;
            }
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
        }
    } // namespace control
} // namespace arcnav
