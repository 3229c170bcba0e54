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

#include "arcnav/common/Progress.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include <unistd.h>

namespace arcnav
{
    ProgressBar::ProgressBar(std::ostream &out, bool terminal) : out_(out), terminal_(terminal)
    {
    }

    ProgressBar &ProgressBar::standardError()
    {
        static ProgressBar bar(std::cerr, isatty(STDERR_FILENO) != 0);
        return bar;
    }

    void ProgressBar::show(const std::string &label, double fraction, const std::string &detail)
    {
        fraction = std::min(1.0, std::max(0.0, fraction));
        const int percent = static_cast<int>(std::lround(100 * fraction));
        const std::lock_guard<std::mutex> lock(mutex_);
        const bool newLabel = label != label_;
        // Reports come as often as the caller likes (a planner's termination condition: every few microseconds):
        // the bar is drawn again only when what it shows changes.
        const bool changed = terminal_ ? percent != percent_ || detail != detail_ : percent / 10 != percent_ / 10;
        if (!newLabel && !changed)
            return;
        if (newLabel)
            endLineLocked();
        label_ = label;
        percent_ = percent;
        detail_ = detail;
        constexpr int width = 30;
        const int filled = static_cast<int>(std::lround(fraction * width));
        std::string bar = label + " [" + std::string(filled, '#') + std::string(width - filled, ' ') + "] " +
                          std::to_string(percent) + '%';
        if (!detail.empty())
            bar += " " + detail;
        if (terminal_)
        {
            out_ << "\r\033[K" << bar << (fraction >= 1.0 ? "\n" : "") << std::flush;
            lineOpen_ = fraction < 1.0;
        }
        else
            out_ << bar << '\n' << std::flush;
    }

    void ProgressBar::endLine()
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        endLineLocked();
    }

    Progress ProgressBar::callback()
    {
        return [this](const std::string &label, double fraction) { show(label, fraction); };
    }

    void ProgressBar::endLineLocked()
    {
        if (lineOpen_)
            out_ << '\n';
        lineOpen_ = false;
        label_.clear();
    }
} // namespace arcnav
