#include "app/parameters.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <functional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/parameter_binding.h"
#include "common/errors.h"

// The framework: the Binder, the table of sections, reading a case file
// with its overrides, and the messages for what deal.II refuses. The
// sections themselves are in parameters_case.cc, parameters_sph.cc,
// parameters_swe.cc and parameters_structures.cc.

namespace tsunamix
{
  using dealii::ParameterHandler;

  namespace parameters
  {
    Binder::Binder(ParameterHandler &prm, const Action action, std::string case_file)
      : prm(prm)
      , action(action)
      , case_file(std::move(case_file))
    {}

    bool Binder::declare_or_read(std::string &text, const std::string &name,
                                 const std::string &default_text,
                                 const dealii::Patterns::PatternBase &pattern,
                                 const std::string &doc)
    {
      if (action == Action::read)
        {
          text = prm.get(name);
          return true;
        }
      prm.declare_entry(name, default_text, pattern, doc);
      return false;
    }

    void Binder::require_default(const bool agree, const std::string &name) const
    {
      if (!agree)
        throw std::logic_error("tsunamix: the default of parameter '" + name +
                               "' in app/parameters_*.cc is not the one in "
                               "common/run_parameters.h");
    }

    namespace
    {
      // the typed reads of ParameterHandler, and the same conversion of a default text
      void get(const ParameterHandler &prm, const std::string &name, double &x)
      {
        x = prm.get_double(name);
      }
      void get(const ParameterHandler &prm, const std::string &name, int &x)
      {
        x = prm.get_integer(name);
      }
      void get(const ParameterHandler &prm, const std::string &name, bool &x)
      {
        x = prm.get_bool(name);
      }
      bool same(const std::string &text, const double x)
      {
        return dealii::Utilities::string_to_double(text) == x;
      }
      bool same(const std::string &text, const int x)
      {
        return dealii::Utilities::string_to_int(text) == x;
      }
      bool same(const std::string &text, const bool x) { return (text == "true") == x; }
    } // namespace

    template <typename T>
    void Binder::bind_value(T &field, const std::string &name, const std::string &default_text,
                            const dealii::Patterns::PatternBase &pattern, const std::string &doc)
    {
      std::string text;
      if (declare_or_read(text, name, default_text, pattern, doc))
        get(prm, name, field);
      else
        require_default(same(default_text, field), name);
    }

    void Binder::operator()(double &field, const std::string &name,
                            const std::string &default_text,
                            const dealii::Patterns::PatternBase &pattern, const std::string &doc)
    {
      bind_value(field, name, default_text, pattern, doc);
    }

    void Binder::operator()(int &field, const std::string &name, const std::string &default_text,
                            const dealii::Patterns::PatternBase &pattern, const std::string &doc)
    {
      bind_value(field, name, default_text, pattern, doc);
    }

    void Binder::operator()(bool &field, const std::string &name, const std::string &default_text,
                            const dealii::Patterns::PatternBase &pattern, const std::string &doc)
    {
      bind_value(field, name, default_text, pattern, doc);
    }

    void Binder::operator()(std::string &field, const std::string &name,
                            const std::string &default_text,
                            const dealii::Patterns::PatternBase &pattern, const std::string &doc)
    {
      if (!declare_or_read(field, name, default_text, pattern, doc))
        require_default(default_text == field, name);
    }

    void Binder::text(std::string &field, const std::string &name,
                      const std::string &default_text,
                      const dealii::Patterns::PatternBase &pattern, const std::string &doc)
    {
      declare_or_read(field, name, default_text, pattern, doc);
    }

    std::string Binder::resolve(const std::string &file) const
    {
      if (!std::filesystem::path(file).is_relative() || case_file.empty())
        return file;
      return (std::filesystem::path(case_file).parent_path() / file).string();
    }

    void Binder::resolve_recorded(std::string &field, const std::string &name)
    {
      if (!reading() || field.empty())
        return;
      field = std::filesystem::absolute(resolve(field)).string();
      prm.set(name, field);
    }

    void check(const bool ok, const std::string &where, const std::string &parameter,
               const std::string &what)
    {
      if (!ok)
        throw InputError(where + ": parameter '" + parameter + "' " + what);
    }
  } // namespace parameters

  namespace
  {
    using namespace parameters;

    /// One subsection (or the top level) of the .prm: its bind and check
    /// functions and the modes whose 'tsunamix params' lists it.
    struct Section
    {
      void (*bind)(Binder &, RunParameters &);
      void (*check)(RunParameters &, const std::string &); ///< may be null
      bool sph, swe, coupled;
    };

    /// In the order they are read and checked (the top level first: the
    /// structures' lists need the mode and dimension; the SWE's boundary
    /// from Inflow before Inflow's own checks, which read its hydrograph
    /// file, so that a hydrograph the SWE cannot take is named as such).
    const Section sections[] = {
      {bind_global, check_global, true, true, true},
      {bind_coastal, check_coastal, true, true, true},
      {bind_dam_break, check_dam_break, true, true, true},
      {bind_periodic_channel, nullptr, true, true, true}, // checked with the SPH
      {bind_swe, check_swe, false, true, true},
      {bind_open_boundaries, check_open_boundaries, true, true, true},
      {bind_sph, check_sph, true, false, true},
      {bind_coupling, nullptr, false, false, true},
      {bind_structures, nullptr, true, false, true}, // checked as it is read
      {bind_output, check_output, true, true, true},
    };

    bool listed(const Section &s, const std::string &mode)
    {
      return mode == "all" || (mode == "sph" && s.sph) || (mode == "swe" && s.swe) ||
             (mode == "coupled" && s.coupled);
    }

    void declare_all(ParameterHandler &prm, const std::string &mode)
    {
      RunParameters defaults;
      Binder        b(prm, Binder::Action::declare);
      for (const auto &s : sections)
        if (listed(s, mode))
          s.bind(b, defaults);
    }

    std::string deal_message(const dealii::ExceptionBase &e)
    {
      std::ostringstream s;
      e.print_info(s);
      // deal.II pads its messages with newlines and runs of blanks: collapse them.
      std::string m, raw = s.str();
      for (const char c : raw)
        {
          const bool blank = c == ' ' || c == '\n' || c == '\t';
          if (blank && (m.empty() || m.back() == ' '))
            continue;
          m += blank ? ' ' : c;
        }
      while (!m.empty() && m.back() == ' ')
        m.pop_back();
      return m;
    }

    std::size_t edit_distance(const std::string &a, const std::string &b)
    {
      std::vector<std::size_t> d(b.size() + 1);
      for (std::size_t j = 0; j <= b.size(); ++j)
        d[j] = j;
      for (std::size_t i = 1; i <= a.size(); ++i)
        {
          std::size_t prev = d[0]++;
          for (std::size_t j = 1; j <= b.size(); ++j)
            {
              const std::size_t cur = d[j];
              const bool        same = std::tolower(a[i - 1]) == std::tolower(b[j - 1]);
              d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (same ? 0 : 1)});
              prev = cur;
            }
        }
      return d[b.size()];
    }

    /// Every declared entry as "Section/Sub/Name" and every subsection as
    /// "Section/Sub/" (from the handler's JSON description).
    std::vector<std::string> declared_paths(const ParameterHandler &prm)
    {
      std::ostringstream s;
      prm.print_parameters(s, ParameterHandler::JSON);
      std::vector<std::string> out;
      auto demangle = [](const std::string &m) {
        // deal.II mangles names: "_XX" is the character of hex code XX
        std::string r;
        for (std::size_t i = 0; i < m.size(); ++i)
          if (m[i] == '_' && i + 2 < m.size() + 0 && std::isxdigit(m[i + 1]) &&
              std::isxdigit(m[i + 2]))
            {
              r += static_cast<char>(std::stoi(m.substr(i + 1, 2), nullptr, 16));
              i += 2;
            }
          else
            r += m[i];
        return r;
      };
      std::function<void(const nlohmann::json &, const std::string &)> walk =
        [&](const nlohmann::json &j, const std::string &path) {
          for (const auto &[key, value] : j.items())
            {
              if (!value.is_object())
                continue;
              const std::string name = demangle(key);
              if (value.contains("value") && !value["value"].is_object())
                out.push_back(path + name);
              else
                {
                  out.push_back(path + name + "/");
                  walk(value, path + name + "/");
                }
            }
        };
      walk(nlohmann::json::parse(s.str()), "");
      return out;
    }

    /// " (did you mean 'X'?)" for the declared entry (or subsection) nearest to
    /// @p name, if one is near enough to be a typo; else "".
    std::string did_you_mean(const ParameterHandler &prm, const std::string &name,
                             const bool subsection)
    {
      std::string best;
      std::size_t best_d = std::string::npos;
      for (const auto &p : declared_paths(prm))
        {
          const bool is_sub = !p.empty() && p.back() == '/';
          if (is_sub != subsection)
            continue;
          std::string last = is_sub ? p.substr(0, p.size() - 1) : p;
          last             = last.substr(last.find_last_of('/') + 1);
          const std::size_t d = std::min(edit_distance(name, last), edit_distance(name, p));
          if (d < best_d)
            best_d = d, best = is_sub ? p.substr(0, p.size() - 1) : p;
        }
      const std::size_t limit = std::max<std::size_t>(2, name.size() / 3);
      return best_d <= limit ? " (did you mean '" + best + "'?)" : "";
    }

    /// The suggestion for a deal.II parse error about an unknown entry or subsection.
    std::string suggestion(const ParameterHandler &prm, const std::string &message)
    {
      const std::string entry = "No entry with name <", sub = "subsection to be entered: ";
      if (const auto a = message.find(entry); a != std::string::npos)
        {
          const auto b = message.find('>', a + entry.size());
          return did_you_mean(prm, message.substr(a + entry.size(), b - a - entry.size()), false);
        }
      if (const auto a = message.find(sub); a != std::string::npos)
        {
          std::string name = message.substr(a + sub.size());
          name             = name.substr(0, name.find_first_of("\n"));
          while (!name.empty() && (name.back() == ' ' || name.back() == '.'))
            name.pop_back();
          return did_you_mean(prm, name, true);
        }
      return "";
    }

    /// "Section/Sub/Name=value" -> enter sections, set the value.
    void apply_override(ParameterHandler &prm, const std::string &spec)
    {
      const auto eq = spec.find('=');
      if (eq == std::string::npos)
        throw InputError("override '-s " + spec +
                         "': expected \"Section/Sub/Name=value\", e.g. "
                         "\"SPH/Particle spacing=0.01\"");
      auto path  = dealii::Utilities::split_string_list(spec.substr(0, eq), '/');
      auto value = dealii::Utilities::trim(spec.substr(eq + 1));
      if (path.empty())
        throw InputError("override '-s " + spec + "': empty parameter name");
      const std::string name = path.back();
      path.pop_back();
      unsigned int entered = 0;
      try
        {
          for (const auto &section : path)
            {
              prm.enter_subsection(section);
              ++entered;
            }
          prm.set(name, value);
        }
      catch (const dealii::ExceptionBase &e)
        {
          for (; entered > 0; --entered)
            prm.leave_subsection();
          std::string hint;
          {
            // a typo in the path: the nearest declared entry
            ParameterHandler fresh;
            declare_all(fresh, "all");
            hint = did_you_mean(fresh, spec.substr(0, eq), false);
          }
          throw InputError("override '-s " + spec + "': parameter '" + spec.substr(0, eq) +
                           "' does not exist or the value is not allowed: " + deal_message(e) +
                           hint + " (see 'tsunamix params')");
        }
      for (; entered > 0; --entered)
        prm.leave_subsection();
    }
  } // namespace

  RunParameters read_parameters(const std::string &case_file,
                                const std::vector<std::string> &overrides)
  {
    ParameterHandler prm;
    declare_all(prm, "all");
    if (!case_file.empty())
      {
        if (!std::filesystem::is_regular_file(case_file))
          throw InputError("case file '" + case_file + "' does not exist or is not a file");
        try
          {
            prm.parse_input(case_file, "", false, false);
          }
        catch (const dealii::ExceptionBase &e)
          {
            const std::string m = deal_message(e);
            throw InputError(case_file + ": " + m + suggestion(prm, m) +
                             "\n(see 'tsunamix params' for every parameter and what is allowed)");
          }
      }
    for (const auto &o : overrides)
      apply_override(prm, o);

    RunParameters p;
    p.case_file = case_file;
    Binder b(prm, Binder::Action::read, case_file);
    for (const auto &s : sections)
      s.bind(b, p);
    for (const auto &s : sections)
      if (s.check)
        s.check(p, b.where());

    // Full effective parameter set, for run.prm.
    std::ostringstream effective;
    prm.print_parameters(effective, ParameterHandler::PRM);
    p.effective_prm = effective.str();
    if (p.output.directory.empty())
      {
        const std::string stem =
          case_file.empty() ? "default" : std::filesystem::path(case_file).stem().string();
        p.output.directory = "out/" + stem;
      }
    return p;
  }

  std::string parameter_documentation(const std::string &mode)
  {
    ParameterHandler prm;
    declare_all(prm, mode);
    std::ostringstream s;
    prm.print_parameters(s, ParameterHandler::PRM);
    return s.str();
  }
} // namespace tsunamix
