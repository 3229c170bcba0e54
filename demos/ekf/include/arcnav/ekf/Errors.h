#ifndef ARCNAV_EKF_ERRORS_H
#define ARCNAV_EKF_ERRORS_H

#include <stdexcept>
#include <string>

namespace arcnav
{
    namespace ekf
    {
        /** \brief A bad configuration: the message names the file, the field and what was expected. */
        class ConfigError : public std::runtime_error
        {
        public:
            /** \brief \a file is the config file (or "<string>"), \a field the YAML key, \a expected what would have
                been accepted, \a got what was found (may be empty). */
            ConfigError(std::string file, std::string field, std::string expected, std::string got = "");

            /** \brief The config file. */
            const std::string &file() const
            {
                return file_;
            }
            /** \brief The offending key (e.g. "odom0_config[3]"). */
            const std::string &field() const
            {
                return field_;
            }
            /** \brief What the key should have held. */
            const std::string &expected() const
            {
                return expected_;
            }

        private:
            std::string file_;
            std::string field_;
            std::string expected_;
        };

        /** \brief A bad sensor or trajectory CSV file: names the file, the line, the column and what was expected. */
        class CsvError : public std::runtime_error
        {
        public:
            /** \brief \a line is 1-based (0 when the file could not be opened). */
            CsvError(std::string file, int line, std::string column, std::string expected, std::string got = "");

            /** \brief The CSV file. */
            const std::string &file() const
            {
                return file_;
            }
            /** \brief 1-based line number. */
            int line() const
            {
                return line_;
            }
            /** \brief The column (field) name. */
            const std::string &column() const
            {
                return column_;
            }

        private:
            std::string file_;
            int line_;
            std::string column_;
        };
    } // namespace ekf
} // namespace arcnav

#endif
