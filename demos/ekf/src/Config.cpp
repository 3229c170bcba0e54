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

#include "arcnav/ekf/Config.h"

#include "arcnav/common/Error.h"
#include "arcnav/common/Yaml.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace arcnav
{
    namespace ekf
    {
        namespace
        {
            // Keys of robot_localization that mean nothing for CSV input; accepted with a warning.
            const std::set<std::string> IGNORED_KEYS = {"map_frame",
                                                        "odom_frame",
                                                        "base_link_frame",
                                                        "world_frame",
                                                        "publish_tf",
                                                        "publish_acceleration",
                                                        "sensor_timeout",
                                                        "transform_time_offset",
                                                        "transform_timeout",
                                                        "print_diagnostics",
                                                        "debug",
                                                        "debug_out_file",
                                                        "use_control",
                                                        "permit_corrected_publication",
                                                        "reset_on_time_jump",
                                                        "predict_to_current_time",
                                                        "dynamic_process_noise_covariance",
                                                        "use_sim_time",
                                                        "control_config",
                                                        "control_timeout",
                                                        "stamped_control",
                                                        "acceleration_limits",
                                                        "deceleration_limits",
                                                        "acceleration_gains",
                                                        "deceleration_gains",
                                                        "disabled_at_startup"};

            // Per-sensor keys we ignore (ROS transport / features that need pose data).
            const std::set<std::string> IGNORED_SENSOR_SUFFIXES = {"_queue_size", "_nodelay", "_differential",
                                                                   "_relative", "_pose_use_child_frame"};

            const char *MASK_EXPECTED =
                "a list of 15 booleans (x y z roll pitch yaw vx vy vz vroll vpitch vyaw ax ay az)";

            /** A robot_localization update mask: 15 booleans, or none when absent. */
            UpdateMask readMask(YamlFields &f, const std::string &key)
            {
                const YAML::Node node = f.get(key);
                UpdateMask mask{};
                if (!node)
                    return mask;
                if (!node.IsSequence() || node.size() != STATE_SIZE)
                    f.fail(node, key, std::string("expected ") + MASK_EXPECTED, describe(node));
                for (int i = 0; i < STATE_SIZE; ++i)
                {
                    bool value = false;
                    if (!node[i].IsScalar() || !YAML::convert<bool>::decode(node[i], value))
                        f.fail(node[i], key + "[" + std::to_string(i) + "] (" + stateName(i) + ")",
                               "expected true or false", describe(node[i]));
                    mask[i] = value;
                }
                return mask;
            }

            StateVector readStateVector(YamlFields &f, const std::string &key, const StateVector &fallback)
            {
                const std::vector<double> v = f.numbers(key, STATE_SIZE, false, Range::finite());
                return v.empty() ? fallback : StateVector(Eigen::Map<const StateVector>(v.data()));
            }

            /** 225 numbers (robot_localization's row-major 15x15) or 15 (the diagonal): a symmetric matrix with a
                diagonal >= 0. */
            StateMatrix readCovariance(YamlFields &f, const std::string &key, const StateMatrix &fallback)
            {
                const YAML::Node node = f.get(key);
                if (!node)
                    return fallback;
                if (!node.IsSequence() || (node.size() != 225 && node.size() != STATE_SIZE))
                    f.fail(node, key, "expected a list of 225 numbers (row-major 15x15) or 15 (the diagonal)",
                           describe(node));
                const std::vector<double> v = f.numbers(key, node.size(), true, Range::finite());
                StateMatrix m = StateMatrix::Zero();
                const bool diagonal = v.size() == STATE_SIZE;
                for (std::size_t k = 0; k < v.size(); ++k)
                    (diagonal ? m(k, k) : m(k / STATE_SIZE, k % STATE_SIZE)) = v[k];
                for (int i = 0; i < STATE_SIZE; ++i)
                {
                    if (m(i, i) < 0.0)
                        f.fail(node, key + " diagonal entry " + std::to_string(i) + " (" + stateName(i) + ")",
                               "expected a variance >= 0", std::to_string(m(i, i)));
                    for (int j = 0; j < i; ++j)
                        if (std::abs(m(i, j) - m(j, i)) > 1e-12 * (1.0 + std::abs(m(i, j))))
                            f.fail(node, key, "expected a symmetric matrix",
                                   "entry (" + std::to_string(i) + "," + std::to_string(j) + ") != (" +
                                       std::to_string(j) + "," + std::to_string(i) + ")");
                }
                return m;
            }

            double positive(YamlFields &f, const std::string &key, double fallback)
            {
                return f.number(key, fallback, Range::above(0.0));
            }

            void checkMask(YamlFields &f, const SensorConfig &sensor)
            {
                for (int i = 0; i < STATE_SIZE; ++i)
                {
                    if (!sensor.mask[i])
                        continue;
                    bool ok = false;
                    std::string provides;
                    if (sensor.type == SensorType::Odometry)
                    {
                        ok = i >= VX && i <= VYAW;
                        provides = "odometry CSV files carry the twist only (vx vy vz vroll vpitch vyaw)";
                    }
                    else
                    {
                        ok = (i >= ROLL && i <= YAW) || (i >= VROLL && i <= VYAW) || i >= AX;
                        provides = "IMU CSV files carry orientation, angular velocity and linear acceleration";
                    }
                    if (!ok)
                        f.fail(f.get(sensor.name + "_config")[i],
                               sensor.name + "_config[" + std::to_string(i) + "] (" + stateName(i) + ")",
                               "expected false: " + provides, "true");
                }
            }

            std::string resolve(const std::string &file, const std::string &path)
            {
                if (path.empty() || file == "<string>")
                    return path;
                const std::filesystem::path p(path);
                if (p.is_absolute())
                    return path;
                return (std::filesystem::path(file).parent_path() / p).string();
            }

            void readSensors(YamlFields &reader, const std::string &prefix, SensorType type, EkfConfig &config)
            {
                for (int n = 0;; ++n)
                {
                    const std::string name = prefix + std::to_string(n);
                    if (!reader.has(name) && !reader.has(name + "_config"))
                        break;
                    SensorConfig sensor;
                    sensor.name = name;
                    sensor.type = type;
                    sensor.path = resolve(reader.file(), reader.string(name, "", "a file name"));
                    reader.require(name + "_config", "a list of 15 booleans for sensor " + name);
                    sensor.mask = readMask(reader, name + "_config");
                    checkMask(reader, sensor);
                    sensor.twistRejectionThreshold =
                        positive(reader, name + "_twist_rejection_threshold", NO_REJECTION);
                    sensor.poseRejectionThreshold = positive(reader, name + "_pose_rejection_threshold", NO_REJECTION);
                    if (type == SensorType::Imu)
                    {
                        sensor.linearAccelerationRejectionThreshold =
                            positive(reader, name + "_linear_acceleration_rejection_threshold", NO_REJECTION);
                        sensor.removeGravitationalAcceleration =
                            reader.boolean(name + "_remove_gravitational_acceleration", false);
                    }
                    config.sensors.push_back(sensor);
                }
            }

            EkfConfig parseNode(YAML::Node root, const std::string &file)
            {
                if (!root.IsDefined() || root.IsNull())
                    throw Error(file, "", "expected a YAML map of robot_localization keys", "an empty document");
                // ROS 2 parameter files: `node_name: {ros__parameters: {...}}`.
                if (root.IsMap() && root.size() == 1 && root.begin()->second.IsMap() &&
                    root.begin()->second["ros__parameters"])
                    root = root.begin()->second["ros__parameters"];

                YamlFields reader(root, file, "", "a YAML map of robot_localization keys");
                EkfConfig config;
                config.source = file;
                config.frequency = positive(reader, "frequency", config.frequency);
                config.gravitationalAcceleration =
                    positive(reader, "gravitational_acceleration", config.gravitationalAcceleration);
                FilterParams &f = config.filter;
                f.twoDMode = reader.boolean("two_d_mode", f.twoDMode);
                f.smoothLaggedData = reader.boolean("smooth_lagged_data", f.smoothLaggedData);
                f.historyLength = reader.number("history_length", f.historyLength, Range::atLeast(0.0));
                f.initialState = readStateVector(reader, "initial_state", f.initialState);
                f.processNoiseCovariance = readCovariance(reader, "process_noise_covariance", f.processNoiseCovariance);
                f.initialEstimateCovariance =
                    readCovariance(reader, "initial_estimate_covariance", f.initialEstimateCovariance);

                readSensors(reader, "odom", SensorType::Odometry, config);
                readSensors(reader, "imu", SensorType::Imu, config);

                for (const auto &item : root)
                {
                    const std::string key = item.first.as<std::string>();
                    if (reader.used().count(key))
                        continue;
                    if (IGNORED_KEYS.count(key))
                    {
                        config.warnings.push_back(key + ": not used with CSV input, ignored");
                        continue;
                    }
                    bool sensorKey = false;
                    for (const std::string &suffix : IGNORED_SENSOR_SUFFIXES)
                        if (key.size() > suffix.size() &&
                            key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0)
                            sensorKey = true;
                    if (sensorKey)
                        config.warnings.push_back(key + ": not supported, ignored");
                    else
                        reader.fail(item.first, key,
                                    "unknown key; expected a key of robot_localization's EKF (see "
                                    "doc/stack.md, EKF config keys)");
                }
                return config;
            }
        } // namespace

        EkfConfig parseConfig(const std::string &yamlText, const std::string &sourceName)
        {
            return parseNode(parseYaml(yamlText, sourceName), sourceName);
        }

        EkfConfig loadConfig(const std::string &path)
        {
            return parseNode(loadYamlFile(path), path);
        }
    } // namespace ekf
} // namespace arcnav
