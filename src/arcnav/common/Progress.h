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

#ifndef ARCNAV_COMMON_PROGRESS_
#define ARCNAV_COMMON_PROGRESS_

#include <functional>
#include <mutex>
#include <ostream>
#include <string>

namespace arcnav
{
    /** \brief The one progress callback of ARC Nav: long work reports what it is doing (\e label) and how far it is
        (\e fraction in [0, 1]), as often as it likes. */
    using Progress = std::function<void(const std::string &label, double fraction)>;

    /** \brief A one-line progress bar, "label [#########         ] 30% detail". On a terminal it is redrawn in place
        whenever what it shows changes; into a file or a pipe it writes a line per label and per 10 % step, without
        carriage returns. Thread-safe: reports may come from any thread. */
    class ProgressBar
    {
    public:
        /** \brief A bar on \e out; \e terminal selects in-place redrawing. */
        ProgressBar(std::ostream &out, bool terminal);

        /** \brief A bar on standard error, redrawn in place when standard error is a terminal. */
        static ProgressBar &standardError();

        /** \brief Shows \e label at \e fraction (clamped to [0, 1]) with an optional \e detail after the percentage. */
        void show(const std::string &label, double fraction, const std::string &detail = "");

        /** \brief Ends the bar's line if one is open, so that other output starts on a line of its own. */
        void endLine();

        /** \brief A Progress callback that shows its reports on this bar. */
        Progress callback();

    private:
        /** \brief endLine() with the mutex held. */
        void endLineLocked();

        /** \brief Where the bar is drawn. */
        std::ostream &out_;
        /** \brief Whether the bar is redrawn in place. */
        const bool terminal_;
        /** \brief Serialises reports from several threads. */
        std::mutex mutex_;
        /** \brief The label shown last (empty: the next report draws a new bar). */
        std::string label_;
        /** \brief The percentage shown last. */
        int percent_{-1};
        /** \brief The detail shown last. */
        std::string detail_;
        /** \brief A terminal bar is drawn and its line not ended. */
        bool lineOpen_{false};
    };
} // namespace arcnav

#endif
