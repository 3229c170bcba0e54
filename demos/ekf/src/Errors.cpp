#include "arcnav/ekf/Errors.h"

namespace arcnav
{
    namespace ekf
    {
        namespace
        {
            std::string configMessage(const std::string &file, const std::string &field, const std::string &expected,
                                      const std::string &got)
            {
                std::string message = file + ": field '" + field + "': expected " + expected;
                if (!got.empty())
                    message += ", got " + got;
                return message;
            }

            std::string csvMessage(const std::string &file, int line, const std::string &column,
                                   const std::string &expected, const std::string &got)
            {
                std::string message = file;
                if (line > 0)
                    message += ":" + std::to_string(line);
                if (!column.empty())
                    message += ": column '" + column + "'";
                message += ": expected " + expected;
                if (!got.empty())
                    message += ", got '" + got + "'";
                return message;
            }
        } // namespace

        ConfigError::ConfigError(std::string file, std::string field, std::string expected, std::string got)
            : std::runtime_error(configMessage(file, field, expected, got)), file_(std::move(file)),
              field_(std::move(field)), expected_(std::move(expected))
        {
        }

        CsvError::CsvError(std::string file, int line, std::string column, std::string expected, std::string got)
            : std::runtime_error(csvMessage(file, line, column, expected, got)), file_(std::move(file)), line_(line),
              column_(std::move(column))
        {
        }
    } // namespace ekf
} // namespace arcnav
