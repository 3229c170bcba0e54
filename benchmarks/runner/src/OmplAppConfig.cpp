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

#include "arcnav/benchmark/OmplAppConfig.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>

#include "arcnav/benchmark/Planners.h"
#include "arcnav/common/Strings.h"

namespace ob = ompl::base;

namespace arcnav
{
    namespace benchmark
    {
        namespace
        {
            std::string resolvePath(const std::string &baseDir, const std::string &path)
            {
                if (path.empty() || path[0] == '/' || baseDir.empty())
                    return path;
                return baseDir + "/" + path;
            }

            const char *kNameCharacters = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.";

            // OMPL.app's planner keys that name kinodynamic planners only (its control-based problems).
            bool isControlPlannerKey(const std::string &key)
            {
                return key == "syclopest" || key == "sycloprrt";
            }

            // The keys of one section (no repeats), with messages "label:line: [section] key: ...".
            class Section
            {
            public:
                Section(const std::string &label, std::string name) : label_(label), name_(std::move(name))
                {
                }

                void add(const IniEntry &e, const std::vector<std::string> &allowed)
                {
                    if (std::find(allowed.begin(), allowed.end(), e.key) == allowed.end())
                        fail(e, "unknown key; expected one of: " + joined(allowed));
                    if (!entries_.emplace(e.key, e).second)
                        fail(e, "given twice (first on line " + std::to_string(entries_.at(e.key).line) +
                                    "); expected each key once");
                }

                [[noreturn]] void fail(const IniEntry &e, const std::string &what) const
                {
                    throw Error(atLine(label_, e.line), "[" + name_ + "] " + e.key, what);
                }

                [[noreturn]] void missing(const std::string &key, const std::string &expected) const
                {
                    throw Error(label_, "[" + name_ + "] " + key, "missing key; expected " + expected);
                }

                const IniEntry *find(const std::string &key) const
                {
                    const auto it = entries_.find(key);
                    return it == entries_.end() ? nullptr : &it->second;
                }

                std::string where(const std::string &key) const
                {
                    const IniEntry *e = find(key);
                    return label_ + (e ? ":" + std::to_string(e->line) : "") + ": [" + name_ + "] " + key;
                }

                std::string string(const std::string &key, const std::string &expected, bool required,
                                   const std::string &fallback = "") const
                {
                    const IniEntry *e = find(key);
                    if (e == nullptr)
                    {
                        if (required)
                            missing(key, expected);
                        return fallback;
                    }
                    if (e->value.empty())
                        fail(*e, "empty value; expected " + expected);
                    return e->value;
                }

                double number(const std::string &key, const std::string &expected, bool required, double fallback = 0.0,
                              double low = -HUGE_VAL, bool positive = false) const
                {
                    const IniEntry *e = find(key);
                    if (e == nullptr)
                    {
                        if (required)
                            missing(key, expected);
                        return fallback;
                    }
                    char *end = nullptr;
                    const double v = std::strtod(e->value.c_str(), &end);
                    if (e->value.empty() || end != e->value.c_str() + e->value.size() || !std::isfinite(v) || v < low ||
                        (positive && v <= 0.0))
                        fail(*e, "expected " + expected + ", got '" + e->value + "'");
                    return v;
                }

            private:
                const std::string &label_;
                std::string name_;
                std::map<std::string, IniEntry> entries_;
            };

            // The [problem] keys OMPL.app's ompl_benchmark declares, and this runner's collision_checking and sampler
            // (OMPL.app reads sampler as a context key). Any other key is a context key (see MeshProblemSpec::context).
            std::vector<std::string> problemKeys()
            {
                std::vector<std::string> keys{"name",
                                              "robot",
                                              "world",
                                              "objective",
                                              "objective.threshold",
                                              "control",
                                              "statespace",
                                              "turningradius",
                                              "threshold",
                                              "solution_length",
                                              "sampler",
                                              "collision_checking"};
                for (const char *end : {"start", "goal"})
                {
                    for (const char *c : {"x", "y", "z", "theta"})
                        keys.push_back(std::string(end) + "." + c);
                    for (const char *c : {"x", "y", "z"})
                        keys.push_back(std::string(end) + ".axis." + c);
                }
                for (const char *bound : {"min", "max"})
                    for (const char *c : {"x", "y", "z"})
                        keys.push_back(std::string("volume.") + bound + "." + c);
                return keys;
            }

            // The existing mesh file of a [problem] key (its content is read when the problem is built).
            std::string meshPath(const Section &problem, const std::string &key, const std::string &baseDir,
                                 bool required)
            {
                const std::string expected = "the path of a mesh file (STL, OBJ, PLY or DAE; relative paths are "
                                             "resolved against the .cfg's folder)";
                const std::string file = problem.string(key, expected, required);
                if (file.empty())
                    return "";
                const std::string path = resolvePath(baseDir, file);
                std::ifstream in(path);
                if (!in)
                    problem.fail(*problem.find(key), "cannot read '" + path + "'; expected " + expected);
                return path;
            }

            // OMPL.app's test for a 2D problem (BenchmarkOptions::isSE2Problem): x, y and theta of both ends, and
            // neither z nor a rotation axis.
            bool isPlanar(const Section &problem)
            {
                for (const char *end : {"start.", "goal."})
                {
                    for (const char *key : {"z", "axis.x", "axis.y", "axis.z"})
                        if (problem.find(end + std::string(key)))
                            return false;
                    for (const char *key : {"x", "y", "theta"})
                        if (!problem.find(end + std::string(key)))
                            return false;
                }
                return true;
            }

            void readPose(const Section &problem, const std::string &end, bool planar, std::array<double, 3> &position,
                          std::array<double, 4> &axisAngle)
            {
                const std::string what = end == "start" ? "the start" : "the goal";
                const std::string needs = "; 3D problems need " + end + ".x, .y, .z, " + end + ".theta and " + end +
                                          ".axis.x, .y, .z, 2D problems " + end + ".x, .y and .theta only";
                const char *axes[] = {"x", "y", "z"};
                for (int i = 0; i < (planar ? 2 : 3); ++i)
                    position[i] = problem.number(end + "." + axes[i],
                                                 "a number (" + what + " position's " + axes[i] + needs + ")", true);
                axisAngle[3] = problem.number(end + ".theta",
                                              "a number (" + what + " rotation's angle in radians" + needs + ")", true);
                if (planar)
                    return;
                for (int i = 0; i < 3; ++i)
                    axisAngle[i] = problem.number(end + ".axis." + axes[i],
                                                  "a number (the " + std::string(axes[i]) + " component of " + what +
                                                      " rotation's axis; OMPL.app writes 3D orientations as axis "
                                                      "and angle" +
                                                      needs + ")",
                                                  true);
                const double norm =
                    std::sqrt(axisAngle[0] * axisAngle[0] + axisAngle[1] * axisAngle[1] + axisAngle[2] * axisAngle[2]);
                if (norm < 1e-9 && std::fabs(axisAngle[3]) > 1e-12)
                    problem.fail(*problem.find(end + ".axis.x"),
                                 "the rotation axis is zero; expected a non-zero axis for a non-zero " + end +
                                     ".theta");
            }

            struct Instance
            {
                std::string key;  // OMPL.app's planner key, e.g. "bitstar2"
                std::string type; // the runner's planner name
                std::string name; // explicit `key.name`, or empty
                int line{0};
                std::vector<IniEntry> parameters;
                std::map<std::string, std::string> context; // `problem.*` keys of this instance
                std::map<std::string, std::string> contextWhere;
            };
        } // namespace

        std::vector<IniEntry> parseIni(const std::string &text, const std::string &label)
        {
            std::vector<IniEntry> entries;
            std::string section;
            std::size_t pos = 0;
            int lineNumber = 0;
            while (pos <= text.size())
            {
                const auto eol = text.find('\n', pos);
                std::string line = text.substr(pos, eol == std::string::npos ? std::string::npos : eol - pos);
                pos = eol == std::string::npos ? text.size() + 1 : eol + 1;
                ++lineNumber;
                const auto hash = line.find('#');
                if (hash != std::string::npos)
                    line.erase(hash);
                line = trim(line);
                if (line.empty() || line[0] == ';')
                    continue;
                const std::string where = atLine(label, lineNumber);
                if (line[0] == '[')
                {
                    if (line.back() != ']' || line.size() < 3)
                        throw Error(where, "", "malformed section header '" + line + "'; expected [name]");
                    section = trim(line.substr(1, line.size() - 2));
                    continue;
                }
                const auto eq = line.find('=');
                if (eq == std::string::npos || trim(line.substr(0, eq)).empty())
                    throw Error(where, "",
                                "'" + line + "' is not a key=value line; expected key=value, [section] or a # comment");
                if (section.empty())
                    throw Error(where, "",
                                "key '" + trim(line.substr(0, eq)) +
                                    "' before any section; expected it under [problem], [benchmark] or [planner]");
                entries.push_back({section, trim(line.substr(0, eq)), trim(line.substr(eq + 1)), lineNumber});
            }
            return entries;
        }

        bool isOmplAppConfigPath(const std::string &path)
        {
            return path.size() > 4 && path.compare(path.size() - 4, 4, ".cfg") == 0;
        }

        const std::map<std::string, std::string> &omplAppPlannerKeys()
        {
            // Every geometric planner key of OMPL.app's ompl_benchmark (BenchmarkOptions::readOptions), 2BIT*, the
            // informed planners of OMPL 1.6+ and `aps` (OMPL.app's own configurations use it for
            // AnytimePathShortening, which ompl_benchmark knows as `anytimepathshortening`).
            static const std::map<std::string, std::string> keys{
                {"bitstar2", "BITstar2-mixed"},
                {"rrtconnect", "RRTConnect"},
                {"rrt", "RRT"},
                {"rrtstar", "RRTstar"},
                {"rrtxstatic", "RRTXstatic"},
                {"informedrrtstar", "InformedRRTstar"},
                {"sorrtstar", "SORRTstar"},
                {"lazyrrt", "LazyRRT"},
                {"lbtrrt", "LBTRRT"},
                {"lazylbtrrt", "LazyLBTRRT"},
                {"trrt", "TRRT"},
                {"est", "EST"},
                {"biest", "BiEST"},
                {"projest", "ProjEST"},
                {"sbl", "SBL"},
                {"kpiece", "KPIECE1"},
                {"bkpiece", "BKPIECE1"},
                {"lbkpiece", "LBKPIECE1"},
                {"prm", "PRM"},
                {"prmstar", "PRMstar"},
                {"lazyprm", "LazyPRM"},
                {"lazyprmstar", "LazyPRMstar"},
                {"spars", "SPARS"},
                {"spars2", "SPARStwo"},
                {"sst", "SST"},
                {"stride", "STRIDE"},
                {"pdst", "PDST"},
                {"fmt", "FMT"},
                {"bfmt", "BFMT"},
                {"bitstar", "BITstar"},
                {"abitstar", "ABITstar"},
                {"aitstar", "AITstar"},
                {"eitstar", "EITstar"},
                {"blitstar", "BLITstar"},
                {"aorrtc", "AORRTC"},
                {"anytimepathshortening", "AnytimePathShortening"},
                {"aps", "AnytimePathShortening"},
                {"cforest", "CForest"},
            };
            return keys;
        }

        namespace
        {
            /** "label:line: [section] key", where an entry stands. */
            std::string entryWhere(const std::string &label, const IniEntry &e)
            {
                return label + ":" + std::to_string(e.line) + ": [" + e.section + "] " + e.key;
            }

            /** The [planner] section, read as ompl_benchmark reads it: `key=` starts an instance of a planner,
                `key.param=value` sets a parameter of the key's latest instance (starting one if there is none),
                `problem.x=value` sets a context key of the latest instance of the last planner named (of the next
                instance if none has been). Keys no planner has are skipped with a warning. */
            class PlannerSection
            {
            public:
                explicit PlannerSection(std::string label) : label_(std::move(label))
                {
                }

                /** Reads one [planner] entry. */
                void add(const IniEntry &e)
                {
                    const std::string where = entryWhere(label_, e);
                    const auto dot = e.key.find('.');
                    const std::string head = e.key.substr(0, dot);
                    if (head == "problem")
                    {
                        const std::string key = dot == std::string::npos ? "" : e.key.substr(dot + 1);
                        if (key.empty())
                            throw Error(where, "", "expected problem.KEY=value (a context key of a planner instance)");
                        if (key == "objective")
                        {
                            objectives.push_back(&e);
                            return;
                        }
                        auto owner = std::find_if(instances.rbegin(), instances.rend(),
                                                  [this](const Instance &i) { return i.key == lastKey_; });
                        if (lastKey_.empty() || owner == instances.rend())
                        {
                            pendingContext_[key] = e.value;
                            pendingWhere_[key] = entryWhere(label_, e);
                        }
                        else
                        {
                            owner->context[key] = e.value;
                            owner->contextWhere[key] = entryWhere(label_, e);
                        }
                        return;
                    }
                    const auto known = omplAppPlannerKeys().find(head);
                    if (known == omplAppPlannerKeys().end())
                    {
                        auto it = std::find_if(skipped_.begin(), skipped_.end(),
                                               [&head](const auto &entry) { return entry.first == head; });
                        if (it == skipped_.end())
                            skipped_.push_back({head, {e.line}});
                        else
                            it->second.push_back(e.line);
                        return;
                    }
                    auto owner = std::find_if(instances.rbegin(), instances.rend(),
                                              [&head](const Instance &i) { return i.key == head; });
                    if (dot == std::string::npos || owner == instances.rend())
                    {
                        instances.push_back({head, known->second, "", e.line, {}, {}, {}});
                        owner = instances.rbegin();
                    }
                    if (!pendingContext_.empty())
                    {
                        for (const auto &kv : pendingContext_)
                        {
                            owner->context[kv.first] = kv.second;
                            owner->contextWhere[kv.first] = pendingWhere_[kv.first];
                        }
                        pendingContext_.clear();
                        pendingWhere_.clear();
                    }
                    lastKey_ = head;
                    if (dot == std::string::npos)
                        return;
                    const std::string parameter = e.key.substr(dot + 1);
                    if (parameter == "name")
                    {
                        if (e.value.empty())
                            throw Error(where, "",
                                        "empty name; expected the planner instance's name in the log, e.g. " +
                                            known->second);
                        owner->name = e.value;
                    }
                    else
                    {
                        if (head == "bitstar2" && parameter == "connection_strategy" && e.value == "adaptive")
                            owner->type = "BITstar2-adaptive";
                        owner->parameters.push_back(e);
                    }
                }

                /** The warnings about skipped keys and context keys after the last instance. */
                void warnAbout(std::vector<std::string> &warnings) const
                {
                    std::vector<std::string> plannerKeys;
                    for (const auto &k : omplAppPlannerKeys())
                        plannerKeys.push_back(k.first);
                    for (const auto &[head, lines] : skipped_)
                    {
                        std::string list;
                        for (int line : lines)
                            list += (list.empty() ? "" : ", ") + std::to_string(line);
                        warnings.push_back(
                            label_ + ":" + list + ": [planner] " + head + ": " +
                            (isControlPlannerKey(head) ? "a planner of control-based (kinodynamic) problems"
                                                       : "not a planner key of ompl_benchmark or this runner") +
                            "; skipped_ with its parameters, as ompl_benchmark skips keys it does not know "
                            "(planner keys: " +
                            joined(plannerKeys) + ")");
                    }
                    if (!pendingContext_.empty())
                        warnings.push_back(pendingWhere_.begin()->second +
                                           ": after the last planner instance; ignored (a problem.* key in [planner] "
                                           "belongs to the latest instance of the planner named last)");
                }

                /** The planner instances, in the file's order. */
                std::vector<Instance> instances;
                /** The `problem.objective` entries of the instances. */
                std::vector<const IniEntry *> objectives;

            private:
                /** The configuration file. */
                std::string label_;
                /** Context keys given before the instance they belong to. */
                std::map<std::string, std::string> pendingContext_, pendingWhere_;
                /** The planner key named last. */
                std::string lastKey_;
                /** Unknown planner keys and their lines. */
                std::vector<std::pair<std::string, std::vector<int>>> skipped_;
            };

            /** The [problem] keys of the robot, the world, start, goal and the volume. */
            void readGeometry(Section &problem, const std::string &baseDir, ProblemSet &set, ProblemSpec &p,
                              MeshProblemSpec &m)
            {
                if (const IniEntry *control = problem.find("control"))
                    problem.fail(*control, "kinodynamic planning ('" + control->value +
                                               "') is not supported; expected a geometric rigid-body problem (no "
                                               "'control' key)");
                m.robotMesh = meshPath(problem, "robot", baseDir, true);
                m.robotWhere = problem.where("robot");
                m.worldMesh = meshPath(problem, "world", baseDir, false);
                m.worldWhere = problem.where("world");
                m.planar = isPlanar(problem);
                if (m.planar)
                    p.kind = "se2_mesh";
                readPose(problem, "start", m.planar, m.startPosition, m.startAxisAngle);
                readPose(problem, "goal", m.planar, m.goalPosition, m.goalAxisAngle);
                const char *axes[] = {"x", "y", "z"};
                const int dims = m.planar ? 2 : 3;
                int volumeKeys = 0;
                for (const char *bound : {"min", "max"})
                    for (int i = 0; i < 3; ++i)
                        if (problem.find(std::string("volume.") + bound + "." + axes[i]))
                        {
                            if (i < dims)
                                ++volumeKeys;
                            else
                                set.warnings.push_back(problem.where(std::string("volume.") + bound + ".z") +
                                                       ": a 2D problem's volume has x and y only; ignored");
                        }
                m.hasVolume = volumeKeys > 0;
                if (m.hasVolume)
                {
                    for (int i = 0; i < dims; ++i)
                    {
                        const std::string lo = std::string("volume.min.") + axes[i];
                        const std::string hi = std::string("volume.max.") + axes[i];
                        const std::string expected =
                            std::string("a number (all ") +
                            (m.planar ? "four volume.min/max.x/y" : "six volume.min/max.x/y/z") + " keys or none)";
                        m.volumeMin[i] = problem.number(lo, expected, true);
                        m.volumeMax[i] = problem.number(hi, expected, true);
                        if (!(m.volumeMin[i] < m.volumeMax[i]))
                            problem.fail(*problem.find(hi), "expected a number above " + lo + " = " +
                                                                problem.find(lo)->value + ", got '" +
                                                                problem.find(hi)->value + "'");
                    }
                }
            }

            /** The [problem] keys of the space, the goal, the objective, the sampler and the collision checking. */
            void readSettings(Section &problem, const std::string &label,
                              const std::vector<const IniEntry *> &plannerObjectives, ProblemSet &set,
                              MeshProblemSpec &m)
            {
                m.stateSpace = problem.string("statespace", "se2, dubins, dubinssymmetric or reedsshepp", false, "se2");
                if (m.stateSpace != "se2" && m.stateSpace != "dubins" && m.stateSpace != "dubinssymmetric" &&
                    m.stateSpace != "reedsshepp")
                    problem.fail(*problem.find("statespace"), "unknown state space '" + m.stateSpace +
                                                                  "'; expected se2, dubins, dubinssymmetric or "
                                                                  "reedsshepp");
                m.turningRadius = problem.number("turningradius", "a positive number (the car's turning radius)", false,
                                                 1.0, 0.0, true);
                if (!m.planar)
                    for (const char *key : {"statespace", "turningradius"})
                        if (const IniEntry *e = problem.find(key))
                            set.warnings.push_back(problem.where(key) +
                                                   ": a 2D (car) setting in a 3D problem; ignored, " +
                                                   "as ompl_benchmark ignores it ('" + e->value + "')");
                m.goalThreshold = problem.number("threshold",
                                                 "a non-negative number (the distance to the goal state "
                                                 "that reaches it)",
                                                 false, 1e-6, 0.0);
                if (problem.find("solution_length"))
                    set.warnings.push_back(problem.where("solution_length") +
                                           ": ignored, as ompl_benchmark's benchmarks ignore it");
                const std::string objectives = "length, max_min_clearance or mechanical_work";
                m.objective = problem.string("objective", objectives, false, "length");
                const IniEntry *objectiveEntry = problem.find("objective");
                for (const IniEntry *e : plannerObjectives)
                {
                    // As ompl_benchmark: one objective for every planner of a configuration.
                    if (objectiveEntry == nullptr)
                    {
                        m.objective = e->value;
                        objectiveEntry = e;
                    }
                    else if (e->value != m.objective)
                        set.warnings.push_back(entryWhere(label, *e) + ": a planner's own objective '" + e->value +
                                               "'; ignored: every planner of a configuration has the same one ('" +
                                               m.objective + "', " + entryWhere(label, *objectiveEntry) + ")");
                }
                if (m.objective != "length" && m.objective != "max_min_clearance" && m.objective != "mechanical_work")
                    throw Error(entryWhere(label, *objectiveEntry), "",
                                "unknown objective '" + m.objective + "'; expected " + objectives);
                if (problem.find("objective.threshold"))
                    m.objectiveThreshold = problem.number("objective.threshold",
                                                          "a number (the cost that satisfies the objective)", false);
                const std::string samplers = "uniform, gaussian, obstacle_based, max_clearance or bridge_test";
                m.sampler = problem.string("sampler", samplers, false, "uniform");
                if (m.sampler != "uniform" && m.sampler != "gaussian" && m.sampler != "obstacle_based" &&
                    m.sampler != "max_clearance" && m.sampler != "bridge_test")
                    problem.fail(*problem.find("sampler"), "unknown sampler '" + m.sampler + "'; expected " + samplers);
                const std::string checking =
                    "discrete (OMPL.app's: one FCL collide per state, motions at the space's resolution), conservative "
                    "(a clearance margin and a motion step from the robot's size) or continuous (FCL's continuous "
                    "collision check of each motion)";
                m.collisionChecking = problem.string("collision_checking", checking, false, "discrete");
                if (m.collisionChecking != "discrete" && m.collisionChecking != "conservative" &&
                    m.collisionChecking != "continuous")
                    problem.fail(*problem.find("collision_checking"),
                                 "unknown collision checking '" + m.collisionChecking + "'; expected " + checking);
            }

            /** The [benchmark] keys. */
            void readBenchmark(Section &bench, const std::string &baseDir, ProblemSet &set)
            {
                set.timeLimit = bench.number("time_limit", "a positive number of seconds", true, 0.0, 0.0, true);
                set.memoryLimit = bench.number("mem_limit", "a positive number of MB", true, 0.0, 0.0, true);
                const double runs = bench.number("run_count", "a positive integer", true, 0.0, 1.0);
                if (runs != std::floor(runs) || runs > 1e6)
                    bench.fail(*bench.find("run_count"),
                               "expected a positive integer, got '" + bench.find("run_count")->value + "'");
                set.runs = static_cast<unsigned int>(runs);
                set.savePaths = bench.string("save_paths", "none, all or shortest", false, "none");
                if (set.savePaths == "best")
                    set.savePaths = "shortest"; // ompl_benchmark's synonym
                if (set.savePaths != "none" && set.savePaths != "all" && set.savePaths != "shortest")
                    bench.fail(*bench.find("save_paths"),
                               "expected none, all or shortest, got '" + set.savePaths + "'");
                const std::string simplify = bench.string("simplify", "1, 0, true or false", false, "0");
                if (simplify != "0" && simplify != "1" && simplify != "true" && simplify != "false")
                    bench.fail(*bench.find("simplify"), "expected 1, 0, true or false, got '" + simplify + "'");
                set.simplify = simplify == "1" || simplify == "true";
                // As ompl_benchmark: the log goes next to the .cfg unless `output` names a folder.
                set.defaultOutDir = bench.find("output")
                                        ? resolvePath(baseDir, bench.string("output", "a folder", true))
                                    : baseDir.empty() ? "."
                                                      : baseDir;
            }

            /** The planner instances as the set's planners: their log names, parameters and context keys. */
            void addPlanners(std::vector<Instance> &instances, const std::string &label, ProblemSet &set)
            {
                std::map<std::string, int> uses;
                for (auto &instance : instances)
                {
                    if (!isAvailablePlanner(instance.type))
                    {
                        set.unavailablePlanners.push_back(instance.type);
                        continue;
                    }
                    std::string instanceName = instance.name;
                    if (instanceName.empty())
                    {
                        instanceName = instance.type;
                        for (const auto &e : instance.parameters)
                            if (instance.key == "bitstar2" && e.key == "bitstar2.connection_strategy")
                                instanceName = "BITstar2-" + e.value;
                        // Repeated planners without a name: BITstar2-mixed, BITstar2-mixed-2, ...
                        const int n = ++uses[instanceName];
                        if (n > 1)
                            instanceName += "-" + std::to_string(n);
                    }
                    if (std::find(set.planners.begin(), set.planners.end(), instanceName) != set.planners.end())
                        throw Error(atLine(label, instance.line), "[planner] " + instance.key,
                                    "planner name '" + instanceName + "' is used twice; expected distinct names (set " +
                                        instance.key + ".name=...)");
                    set.planners.push_back(instanceName);
                    if (instanceName != instance.type)
                        set.plannerTypes[instanceName] = instance.type;
                    for (const auto &e : instance.parameters)
                    {
                        const std::string parameter = e.key.substr(e.key.find('.') + 1);
                        set.plannerParameters[instanceName][parameter] = e.value;
                        set.parameterWhere[instanceName][parameter] = entryWhere(label, e);
                    }
                    if (!instance.context.empty())
                    {
                        set.plannerContext[instanceName] = instance.context;
                        set.plannerContextWhere[instanceName] = instance.contextWhere;
                    }
                }
                if (set.planners.empty())
                    throw Error(label, "[planner]",
                                "none of the planners is in this build's OMPL (" + joined(set.unavailablePlanners) +
                                    ")");
            }
        } // namespace

        ProblemSet parseOmplAppConfig(const std::string &text, const std::string &label, const std::string &baseDir)
        {
            const std::vector<IniEntry> entries = parseIni(text, label);
            Section problem(label, "problem");
            Section bench(label, "benchmark");
            PlannerSection planners(label);
            MeshProblemSpec m;
            ProblemSet set;
            const std::vector<std::string> pKeys = problemKeys();
            const std::vector<std::string> bKeys{"time_limit", "mem_limit", "run_count",
                                                 "save_paths", "output",    "simplify"};
            for (const auto &e : entries)
            {
                if (e.section == "problem")
                {
                    if (std::find(pKeys.begin(), pKeys.end(), e.key) != pKeys.end())
                        problem.add(e, pKeys);
                    else if (!m.context.emplace(e.key, e.value).second)
                        throw Error(entryWhere(label, e), "", "given twice; expected each key once");
                    else
                        m.contextWhere[e.key] = entryWhere(label, e);
                }
                else if (e.section == "benchmark")
                    bench.add(e, bKeys);
                else if (e.section == "planner")
                    planners.add(e);
                else
                    throw Error(atLine(label, e.line), "[" + e.section + "]",
                                "unknown section; expected [problem], [benchmark] or [planner]");
            }
            planners.warnAbout(set.warnings);

            set.file = label;
            ProblemSpec p;
            p.kind = "se3_mesh";
            p.where = label;
            std::string name = problem.string("name", "an identifying name for the problem", true);
            std::replace_if(
                name.begin(), name.end(),
                [](char c) { return std::string(kNameCharacters).find(c) == std::string::npos; }, '_');
            p.name = name;
            set.name = name;
            readGeometry(problem, baseDir, set, p, m);
            readSettings(problem, label, planners.objectives, set, m);
            p.mesh = m;
            readBenchmark(bench, baseDir, set);
            p.timeLimit = set.timeLimit;
            set.problems.push_back(p);

            if (planners.instances.empty())
                throw Error(label, "[planner]",
                            "no planners; expected at least one planner key, e.g. 'rrtconnect=' or 'bitstar2='");
            addPlanners(planners.instances, label, set);
            return set;
        }
    } // namespace benchmark
} // namespace arcnav
