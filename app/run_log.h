#pragma once
/**
 * @file run_log.h
 * What a run prints: to stdout (rank 0) and to the output directory's
 * log.txt, with a progress line that a terminal rewrites in place.
 */
#include <fstream>
#include <string>

namespace tsunamix::app
{
  /// Seconds on a monotonic clock (only differences mean anything).
  double wall_clock();

  /// Is the user's screen at the other end of stdout (under mpirun: the
  /// launcher's stdout)?
  bool stdout_is_terminal();

  /// A duration for a person: "42s", "3m07s", "2h05m"; "?" if unknown.
  std::string format_seconds(double s);

  /**
   * Everything printed goes to stdout (rank 0) and to log.txt. The
   * progress line is rewritten in place on a terminal; elsewhere (a file,
   * a pipe) it is printed as a line every 10 s. Other ranks print nothing.
   */
  class Log
  {
  public:
    /// Open @p path (on the root only), appended to when @p append (a resumed run).
    Log(const std::string &path, bool root, bool append);
    /// One line to stdout and to log.txt.
    void line(const std::string &s);
    /// The progress line: in place on a terminal; to log.txt (and a
    /// non-terminal stdout) only when @p to_file.
    void progress(const std::string &s, bool to_file);
    /// To log.txt only (details the terminal does not need).
    void file_only(const std::string &s);
    /// End a progress line left on the terminal.
    void finish_progress();

  private:
    bool          root, terminal;
    bool          progress_shown = false;
    std::ofstream file;
  };
} // namespace tsunamix::app
