/* Authors: ARC Nav authors. BSD licence, see the repository's LICENSE. */

#ifndef ARCNAV_ERROR_
#define ARCNAV_ERROR_

#include <stdexcept>
#include <string>

namespace arcnav
{
    /** \brief The one error type of the world layer: thrown when user input (a file, a field, an argument)
        is not what was expected. The message names the input, the field and what was expected. */
    class Error : public std::runtime_error
    {
    public:
        /** \brief An error about \e input (a file name or an argument name), its \e field, and what was \e expected. */
        Error(const std::string &input, const std::string &field, const std::string &expected)
            : std::runtime_error(input + ": " + field + ": " + expected), input_(input), field_(field)
        {
        }

        /** \brief The file or argument that was wrong. */
        const std::string &input() const
        {
            return input_;
        }

        /** \brief The field inside the input that was wrong. */
        const std::string &field() const
        {
            return field_;
        }

    private:
        std::string input_;
        std::string field_;
    };
} // namespace arcnav

#endif
