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

#include "arcnav/benchmark/Config.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "arcnav/common/Strings.h"
#include "arcnav/common/Yaml.h"

#include "arcnav/benchmark/OmplAppConfig.h"
#include "arcnav/benchmark/Planners.h"

namespace arcnav
{
    namespace benchmark
    {
        namespace
        {
            // Fields every problem may have, and the extra fields of each kind.
            const std::vector<std::string> kCommonProblemFields{"name", "kind", "time_limit"};
            const std::map<std::string, std::vector<std::string>> &kindFields()
            {
                static const std::map<std::string, std::vector<std::string>> fields{
                    {"random_boxes", {"dimension", "seed", "num_boxes", "obstacle_fraction"}},
                    {"wall_gap", {"dimension", "gap_width", "wall_thickness"}},
                    {"start_enclosure", {"dimension", "enclosure_half_size", "wall_thickness", "opening"}},
                    {"goal_enclosure", {"dimension", "enclosure_half_size", "wall_thickness", "opening"}},
                    {"double_enclosure", {"dimension", "enclosure_half_size", "wall_thickness", "opening"}},
                    {"se2_boxes", {"seed"}},
                    {"se3_boxes", {"seed"}},
                    {"dubins_boxes", {"seed", "turning_radius"}},
                    {"reeds_shepp_boxes", {"seed", "turning_radius"}},
                    {"grid_map", {"map_file"}},
                    {"kinematic_chain", {"links", "gap", "wall_segments"}},
                    {"hypercube_corridor", {"dimension", "width"}},
                    {"octomap", {"map", "robot", "space", "height", "engine", "unknown", "margin", "start", "goal"}},
                    {"sim_world",
                     {"world", "resolution", "robot", "space", "height", "engine", "unknown", "margin", "start",
                      "goal"}},
                };
                return fields;
            }

            bool isEnclosure(const std::string &kind)
            {
                return kind == "start_enclosure" || kind == "goal_enclosure" || kind == "double_enclosure";
            }

            std::string resolvePath(const std::string &baseDir, const std::string &path)
            {
                if (path.empty() || path[0] == '/' || baseDir.empty())
                    return path;
                return baseDir + "/" + path;
            }

            // The fields of the 3D-map kinds (octomap, sim_world). The robot description is checked when the problem
            // is built (by the 3D-world layer; --check builds every problem).
            void readMap(YamlFields &r, const std::string &baseDir, ProblemSpec &p)
            {
                auto &m = p.map;
                auto &o = m.options;
                if (p.kind == "octomap")
                {
                    m.file = resolvePath(baseDir, r.requiredString("map", "the path of an OctoMap file (.bt or .ot)"));
                    if (!std::ifstream(m.file))
                        r.fail(r.get("map"), "map",
                               "cannot read '" + m.file +
                                   "'; expected an existing, readable .bt or .ot file (relative paths are resolved "
                                   "against the config's folder)");
                }
                else
                {
                    m.world = r.requiredString("world", "'lab', 'corridor' or the path of a simulator world YAML file");
                    if (m.world != "lab" && m.world != "corridor")
                    {
                        m.world = resolvePath(baseDir, m.world);
                        if (!std::ifstream(m.world))
                            r.fail(r.get("world"), "world",
                                   "cannot read '" + m.world +
                                       "'; expected 'lab', 'corridor' or an existing world YAML file (relative paths "
                                       "are resolved against the config's folder)");
                    }
                    m.resolution = r.number("resolution", 0.05, Range::closed(0.01, 1.0));
                }
                o.robot =
                    r.requiredString("robot", "a body description (point, sphere:R, box:SX,SY,SZ, mesh:FILE, ...)");
                if (o.robot.rfind("mesh:", 0) == 0)
                    o.robot = "mesh:" + resolvePath(baseDir, o.robot.substr(5));
                o.space = r.choice("space", {"r3", "se2", "se3"}, "r3");
                o.height = r.number("height", 0.0, Range::closed(-1e6, 1e6));
                o.engine = r.choice("engine", {"fast", "exact"}, "fast");
                o.unknown = r.choice("unknown", {"occupied", "free"}, "occupied");
                o.margin = r.number("margin", 0.0, Range::closed(0.0, 10.0));
                const std::size_t count = o.space == "se3" ? 7u : 3u;
                const std::string expected = o.space == "r3"    ? "[x, y, z]"
                                             : o.space == "se2" ? "[x, y, yaw]"
                                                                : "[x, y, z, qx, qy, qz, qw]";
                for (const char *field : {"start", "goal"})
                {
                    const YAML::Node n = r.require(field, "a list " + expected + " (space " + o.space + ")");
                    std::vector<double> values;
                    double v = 0.0;
                    if (n.IsSequence())
                        for (const auto &item : n)
                            if (item.IsScalar() && YAML::convert<double>::decode(item, v) && std::isfinite(v))
                                values.push_back(v);
                    if (!n.IsSequence() || values.size() != n.size() || values.size() != count)
                        r.fail(n, field,
                               "expected a list of " + std::to_string(count) + " numbers " + expected + " for space " +
                                   o.space + ", got " + describe(n));
                    (std::string(field) == "start" ? o.start : o.goal) = values;
                }
            }

            ProblemSpec readProblem(const std::string &label, const std::string &baseDir, const YAML::Node &node,
                                    std::size_t index, double defaultTime)
            {
                const std::string path = "problems[" + std::to_string(index) + "]";
                YamlFields r(node, label, path, "a mapping with at least 'name' and 'kind'");
                ProblemSpec p;
                p.where = r.where(node);
                p.name = r.requiredString("name", "a problem name (letters, digits, '_', '-', '.')");
                if (p.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") !=
                    std::string::npos)
                    r.fail(r.get("name"), "name",
                           "expected letters, digits, '_', '-' or '.' only, got '" + p.name + "'");
                std::vector<std::string> kinds;
                for (const auto &k : kindFields())
                    kinds.push_back(k.first);
                p.kind = r.requiredString("kind", "one of: " + joined(kinds));
                const auto fields = kindFields().find(p.kind);
                if (fields == kindFields().end())
                    r.fail(r.get("kind"), "kind",
                           "unknown problem kind '" + p.kind + "'; expected one of: " + joined(kinds));
                std::vector<std::string> allowed = kCommonProblemFields;
                allowed.insert(allowed.end(), fields->second.begin(), fields->second.end());
                r.rejectOthers(allowed, "for kind '" + p.kind + "'");

                p.timeLimit = r.number("time_limit", defaultTime, Range::openClosed(0.0, 1e6));
                const auto &f = fields->second;
                auto uses = [&f](const char *field) { return std::find(f.begin(), f.end(), field) != f.end(); };
                if (p.kind == "hypercube_corridor") // its own checker: no 16-coordinate position buffer
                    p.dimension = static_cast<unsigned int>(r.requiredInteger("dimension", 2, 1000));
                else if (uses("dimension"))
                    p.dimension = static_cast<unsigned int>(r.requiredInteger("dimension", 2, 16));
                if (p.kind == "kinematic_chain")
                {
                    p.links = static_cast<unsigned int>(r.requiredInteger("links", 2, 1000));
                    const double fallback = std::log(static_cast<double>(p.links)) / p.links;
                    p.chainGap = r.number("gap", fallback, Range::openClosed(0.0, 0.5));
                    p.wallSegments = static_cast<unsigned int>(
                        r.integer("wall_segments", p.links - 1, 1, static_cast<long long>(p.links) - 1));
                }
                if (p.kind == "hypercube_corridor")
                {
                    p.corridorWidth = r.number("width", 0.1, Range::openClosed(0.0, 0.5));
                    if (p.corridorWidth >= 0.5)
                        r.fail(r.get("width"), "width",
                               "expected a half-width below 0.5 (the tubes of two edges would cover the cube), got " +
                                   std::to_string(p.corridorWidth));
                }
                if (uses("seed"))
                    p.seed = static_cast<std::uint32_t>(r.integer("seed", 1, 0, 4294967295ul));
                p.numBoxes = static_cast<unsigned int>(r.integer("num_boxes", 0, 0, 100000));
                p.obstacleFraction = r.number("obstacle_fraction", 0.3, Range::closed(0.0, 0.9));
                p.gapWidth = r.number("gap_width", 0.1, Range::openClosed(0.0, 0.5));
                if (isEnclosure(p.kind))
                {
                    p.wallThickness = r.number("wall_thickness", 0.02, Range::openClosed(0.0, 0.1));
                    p.enclosureHalfSize = r.number("enclosure_half_size", 0.1, Range::openClosed(0.0, 0.2));
                    p.opening = r.number("opening", 0.05, Range::openClosed(0.0, 0.2));
                    if (p.opening >= 2.0 * p.enclosureHalfSize)
                        r.fail(r.get("opening"), "opening",
                               "expected an opening narrower than the enclosure (2 x enclosure_half_size = " +
                                   std::to_string(2.0 * p.enclosureHalfSize) + ")");
                }
                else
                    p.wallThickness = r.number("wall_thickness", 0.05, Range::openClosed(0.0, 0.5));
                p.turningRadius = r.number("turning_radius", 0.08, Range::openClosed(0.0, 1.0));
                if (uses("map_file"))
                {
                    const std::string file = r.requiredString("map_file", "the path of an ASCII map file");
                    p.mapFile = resolvePath(baseDir, file);
                    std::ifstream in(p.mapFile);
                    if (!in)
                        r.fail(r.get("map_file"), "map_file",
                               "cannot read '" + p.mapFile +
                                   "'; expected an existing, readable ASCII map file "
                                   "(relative paths are resolved against the config's folder)");
                }
                if (uses("robot"))
                    readMap(r, baseDir, p);
                return p;
            }
        } // namespace

        const std::vector<std::string> &problemKinds()
        {
            static const std::vector<std::string> kinds = []
            {
                std::vector<std::string> k;
                for (const auto &entry : kindFields())
                    k.push_back(entry.first);
                return k;
            }();
            return kinds;
        }

        ProblemSet parseProblemSet(const std::string &text, const std::string &label, const std::string &baseDir)
        {
            YamlFields r(parseYaml(text, label), label, "",
                         "a YAML mapping with the fields name, planners and problems");
            r.rejectOthers({"name", "time_limit", "memory_limit", "runs", "time_between_updates", "simplify", "seed",
                            "planners", "planner_parameters", "problems"},
                           "at the top level");

            ProblemSet set;
            set.file = label;
            set.name = r.requiredString("name", "the name of the problem set");
            set.timeLimit = r.number("time_limit", 1.0, Range::openClosed(0.0, 1e6));
            set.memoryLimit = r.number("memory_limit", 4096.0, Range::openClosed(0.0, 1e7));
            set.runs = static_cast<unsigned int>(r.integer("runs", 50, 1, 1000000));
            set.timeBetweenUpdates = r.number("time_between_updates", 0.001, Range::openClosed(0.0, 1.0));
            set.simplify = r.boolean("simplify", false);
            set.seed = static_cast<std::uint32_t>(r.integer("seed", 1, 0, 4294967295ul));

            const YAML::Node planners = r.require("planners", "a list of planner names");
            if (!planners.IsSequence() || planners.size() == 0)
                r.fail(planners, "planners", "expected a non-empty list of planner names, got " + describe(planners));
            std::set<std::string> seen;
            for (std::size_t i = 0; i < planners.size(); ++i)
            {
                const YAML::Node n = planners[i];
                const std::string field = "planners[" + std::to_string(i) + "]";
                if (!n.IsScalar())
                    r.fail(n, field, "expected a planner name, got " + describe(n));
                const std::string name = n.Scalar();
                if (!isKnownPlanner(name))
                    r.fail(n, field, "unknown planner '" + name + "'; expected one of: " + joined(knownPlanners()));
                if (!seen.insert(name).second)
                    r.fail(n, field, "planner '" + name + "' is listed twice; expected each planner once");
                if (isAvailablePlanner(name))
                    set.planners.push_back(name);
                else
                    set.unavailablePlanners.push_back(name);
            }

            if (const YAML::Node params = r.get("planner_parameters"))
            {
                if (!params.IsMap())
                    r.fail(params, "planner_parameters",
                           "expected a mapping from planner name to a mapping of parameter values");
                for (const auto &entry : params)
                {
                    const std::string planner = entry.first.Scalar();
                    const std::string field = "planner_parameters." + planner;
                    if (!seen.count(planner))
                        r.fail(entry.first, field,
                               "planner '" + planner +
                                   "' is not in 'planners'; expected one of: " + joined(set.planners));
                    if (!entry.second.IsMap())
                        r.fail(entry.second, field, "expected a mapping of parameter name to value");
                    for (const auto &kv : entry.second)
                    {
                        if (!kv.second.IsScalar())
                            r.fail(kv.second, field + "." + kv.first.Scalar(), "expected a scalar value");
                        set.plannerParameters[planner][kv.first.Scalar()] = kv.second.Scalar();
                    }
                }
            }

            const YAML::Node problems = r.require("problems", "a list of problems");
            if (!problems.IsSequence() || problems.size() == 0)
                r.fail(problems, "problems", "expected a non-empty list of problems, got " + describe(problems));
            std::set<std::string> names;
            for (std::size_t i = 0; i < problems.size(); ++i)
            {
                ProblemSpec p = readProblem(label, baseDir, problems[i], i, set.timeLimit);
                if (!names.insert(p.name).second)
                    throw Error(p.where, "problems[" + std::to_string(i) + "].name",
                                "problem name '" + p.name + "' is used twice; expected unique names");
                set.problems.push_back(std::move(p));
            }
            return set;
        }

        ProblemSet loadProblemSet(const std::string &path)
        {
            std::ifstream in(path);
            if (!in)
                throw Error(path, "",
                            "cannot open the configuration file; expected a readable YAML file (or an OMPL.app .cfg "
                            "file)");
            std::stringstream text;
            text << in.rdbuf();
            const auto slash = path.find_last_of('/');
            const std::string baseDir = slash == std::string::npos ? "." : path.substr(0, slash);
            if (isOmplAppConfigPath(path))
                return parseOmplAppConfig(text.str(), path, baseDir);
            return parseProblemSet(text.str(), path, baseDir);
        }
    } // namespace benchmark
} // namespace arcnav
