#include "cli_numbers.h"

#include <sstream>
#include <stdexcept>

namespace pv::app {

std::vector<float> parse_numbers(const std::string& text, const char* what) {
    std::vector<float> out;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        size_t used = 0;
        try {
            out.push_back(std::stof(item, &used));
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0 || used != item.size())
            throw std::invalid_argument(std::string(what) + ": \"" + item + "\" is not a number");
    }
    return out;
}

}  // namespace pv::app
