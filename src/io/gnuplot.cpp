#include "io/gnuplot.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace hlpm {

std::string gnuplot_preamble(const std::string& script) {
  const std::string command = script.substr(0, script.find('.'));
  return "# Written by hlpm " + command + ": run `gnuplot " + script +
         "` in this directory to redraw the plots.\n"
         "set terminal pngcairo size 960,640 noenhanced font ',11'\n";
}

std::string gnuplot_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') q.append("''");
    else q.push_back(c);
  }
  return q + "'";
}

std::string run_gnuplot(const std::filesystem::path& dir, const std::string& script) {
  // fork and exec rather than std::system: no shell between the path and gnuplot.
  const pid_t pid = ::fork();
  if (pid < 0) return "cannot start gnuplot (fork failed)";
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    const int log = ::open("plots/gnuplot.log", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (log >= 0) {
      ::dup2(log, STDOUT_FILENO);
      ::dup2(log, STDERR_FILENO);
    }
    ::execlp("gnuplot", "gnuplot", script.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) < 0) return "gnuplot: wait failed";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) return "gnuplot not found (Debian: gnuplot-nox)";
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return "gnuplot failed (see " + (dir / "plots/gnuplot.log").string() + ")";
  return "";
}

}  // namespace hlpm
