#include "config/run_main.hpp"

#include <exception>
#include <iostream>

#include "config/argument_error.hpp"
#include "config/config_error.hpp"

namespace vtt::config {

int run_main(std::string_view program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const ConfigError& error) {
    std::cerr << program << ": " << error.what() << '\n';
    return kExitConfigError;
  } catch (const ArgumentError& error) {
    std::cerr << program << ": " << error.what() << " (try --help)\n";
    return kExitConfigError;
  } catch (const std::exception& error) {
    std::cerr << program << ": error: " << error.what() << '\n';
    return kExitFailure;
  }
}

}  // namespace vtt::config
