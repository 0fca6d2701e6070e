#include "common/app/ReportErrors.hpp"

#include <exception>
#include <iostream>

#include "common/config/ConfigError.hpp"

namespace railcosim::app {

int reportErrors(const std::string& program, const std::function<int()>& body, int otherErrorExit) {
  try {
    return body();
  } catch (const config::ConfigError& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return kConfigErrorExit;
  } catch (const std::exception& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return otherErrorExit;
  }
}

}  // namespace railcosim::app
