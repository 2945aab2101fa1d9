#include "gnuplot.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <stdexcept>
#include <vector>

extern char** environ;

namespace meniscus::cli {

std::string gnuplot_text(std::string text) {
  for (char& c : text)
    if (c == '"' || c == '\n' || c == '\r' || c == ',') c = c == ',' ? ';' : '\'';
  return text;
}

void run_gnuplot(const std::filesystem::path& script, const std::string& program) {
  const std::string script_text = script.string();
  std::vector<char*> argv{const_cast<char*>(program.c_str()),
                          const_cast<char*>(script_text.c_str()), nullptr};
  pid_t pid = 0;
  if (posix_spawnp(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("cannot start " + program +
                             " (install gnuplot-nox: deploy/install-deps.sh)");
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(program + " failed on " + script_text);
}

}  // namespace meniscus::cli
