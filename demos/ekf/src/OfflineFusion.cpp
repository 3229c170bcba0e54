#include "arcnav/ekf/OfflineFusion.h"

#include "arcnav/ekf/Errors.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace arcnav
{
    namespace ekf
    {
        namespace
        {
            struct Event
            {
                double t;
                std::size_t recording;
                std::size_t index;
            };
        } // namespace

        FusionResult fuseRecordings(const EkfConfig &config, const std::vector<SensorRecording> &recordings)
        {
            std::vector<Event> events;
            for (std::size_t r = 0; r < recordings.size(); ++r)
            {
                const SensorRecording &rec = recordings[r];
                const std::size_t n = rec.sensor.type == SensorType::Odometry ? rec.odometry.size() : rec.imu.size();
                for (std::size_t i = 0; i < n; ++i)
                    events.push_back(
                        {rec.sensor.type == SensorType::Odometry ? rec.odometry[i].t : rec.imu[i].t, r, i});
            }
            std::stable_sort(events.begin(), events.end(),
                             [](const Event &a, const Event &b)
                             { return std::tie(a.t, a.recording) < std::tie(b.t, b.recording); });

            FusionResult result;
            if (events.empty())
                return result;
            Estimator estimator(config.filter);
            const double period = 1.0 / config.frequency;
            const double t0 = events.front().t;
            std::size_t nextOutput = 0;
            auto emitUpTo = [&](double t)
            {
                // Outputs strictly before t can be written: no later measurement changes them any more.
                for (;; ++nextOutput)
                {
                    const double tOut = t0 + static_cast<double>(nextOutput) * period;
                    if (tOut >= t)
                        break;
                    result.poses.push_back(toTumPose(tOut, estimator.predictedState(tOut)));
                }
            };

            for (const Event &e : events)
            {
                emitUpTo(e.t);
                const SensorRecording &rec = recordings[e.recording];
                if (rec.sensor.type == SensorType::Odometry)
                {
                    if (auto m = toMeasurement(rec.odometry[e.index], rec.sensor, config.filter.twoDMode))
                        estimator.addMeasurement(*m);
                }
                else
                {
                    const Eigen::Vector3d rpy = estimator.state().segment<3>(ROLL);
                    for (const Measurement &m : toMeasurements(rec.imu[e.index], rec.sensor, config.filter.twoDMode,
                                                               config.gravitationalAcceleration, rpy))
                        estimator.addMeasurement(m);
                }
            }
            emitUpTo(std::nextafter(events.back().t, INFINITY));
            result.statistics = estimator.statistics();
            return result;
        }

        FusionResult fuseFiles(const EkfConfig &config)
        {
            std::vector<SensorRecording> recordings;
            for (const SensorConfig &sensor : config.sensors)
            {
                if (sensor.path.empty())
                    throw ConfigError(config.source, sensor.name,
                                      sensor.type == SensorType::Odometry ? "the path of an odometry CSV file"
                                                                          : "the path of an IMU CSV file",
                                      "nothing");
                SensorRecording rec;
                rec.sensor = sensor;
                if (sensor.type == SensorType::Odometry)
                    rec.odometry = readOdometryCsv(sensor.path);
                else
                    rec.imu = readImuCsv(sensor.path);
                recordings.push_back(std::move(rec));
            }
            return fuseRecordings(config, recordings);
        }
    } // namespace ekf
} // namespace arcnav
