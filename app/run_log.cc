#include "app/run_log.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace tsunamix::app
{
  double wall_clock()
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
  }

  /// Under mpirun the ranks' stdout is whatever Open MPI made of it (a
  /// pseudo-terminal even when mpirun's own output goes to a file), so ask
  /// about the stdout of the launcher (the parent process) instead; a
  /// singleton run asks its own.
  bool stdout_is_terminal()
  {
    const bool launched = std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") ||
                          std::getenv("PMIX_RANK");
    if (!launched)
      return isatty(STDOUT_FILENO);
    char        link[512];
    const auto  fd = "/proc/" + std::to_string(getppid()) + "/fd/1";
    const auto  n  = readlink(fd.c_str(), link, sizeof(link) - 1);
    if (n <= 0)
      return false;
    link[n] = '\0';
    const std::string target(link);
    return target.rfind("/dev/pts/", 0) == 0 || target.rfind("/dev/tty", 0) == 0;
  }

  std::string format_seconds(double s)
  {
    if (!std::isfinite(s) || s < 0)
      return "?";
    std::ostringstream o;
    const long        n = std::lround(s);
    if (n >= 3600)
      o << n / 3600 << "h" << std::setw(2) << std::setfill('0') << (n % 3600) / 60 << "m";
    else if (n >= 60)
      o << n / 60 << "m" << std::setw(2) << std::setfill('0') << n % 60 << "s";
    else
      o << n << "s";
    return o.str();
  }

  Log::Log(const std::string &path, const bool root, const bool append)
    : root(root)
    , terminal(root && stdout_is_terminal())
  {
    if (root)
      file.open(path, append ? std::ios::app : std::ios::trunc);
  }

  void Log::line(const std::string &s)
  {
    if (!root)
      return;
    if (progress_shown)
      {
        std::cout << "\n";
        progress_shown = false;
      }
    std::cout << s << std::endl;
    file << s << std::endl;
  }

  void Log::progress(const std::string &s, const bool to_file)
  {
    if (!root)
      return;
    if (terminal)
      {
        std::cout << "\r" << s << "\033[K" << std::flush;
        progress_shown = true;
      }
    else if (to_file)
      std::cout << s << std::endl;
    if (to_file)
      file << s << std::endl;
  }

  void Log::file_only(const std::string &s)
  {
    if (root)
      file << s << std::endl;
  }

  void Log::finish_progress()
  {
    if (root && progress_shown)
      std::cout << "\n";
    progress_shown = false;
  }
} // namespace tsunamix::app
