// crackdiff: compares two files of the same crackkit format within a tolerance
// (docs/crackdiff.md). Exit 0 same, 1 different, 2 usage error or a file that
// cannot be read or is not of the other's format.
#include <cmath>
#include <iostream>

#include "crackkit/cli.hpp"
#include "crackkit/diff.hpp"
#include "crackkit/error.hpp"

int main(int argc, char** argv) {
  crackkit::Tool tool("crackdiff",
                      "Compares two crackkit files (stage JSON, pattern OBJ+JSON, pieces glTF/GLB/OBJ + manifest) "
                      "within a tolerance: exit 0 same, 1 different (summary on stdout), 2 usage or unreadable.");
  auto& app = tool.app();
  std::string a, b;
  crackkit::DiffOptions opt;
  bool no_follow = false;
  std::vector<std::string> ignore;
  app.add_option("A", a, "First file ('-' = stdin, JSON only)")->required();
  app.add_option("B", b, "Second file, of the same format")->required();
  app.add_option("--tol", opt.tol, "Numbers a, b are the same when |a-b| <= tol * max(1, |a|, |b|)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--ignore", ignore, "Also skip this JSON key at any depth (repeatable; generator is always skipped)");
  app.add_flag("--no-follow", no_follow, "Do not compare the files a JSON names (pattern OBJ, library entries)");
  app.footer(
      "\nExit codes:\n"
      "  0  same within tolerance\n"
      "  1  different (a summary on stdout unless --quiet)\n"
      "  2  usage error, a file that cannot be read, or two files of different formats\n"
      "  4  cannot write output\n");
  int rc = 0;
  int tool_rc = tool.run(argc, argv, [&] {
    opt.follow = !no_follow;
    for (const auto& k : ignore) opt.ignore.push_back(k);
    if (!std::isfinite(opt.tol)) crackkit::fail_usage("--tol: must be a finite number in [0, 1]");
    if (a == "-" && b == "-") crackkit::fail_usage("only one of A and B can be '-' (stdin)");
    crackkit::DiffReport r;
    try {
      r = crackkit::diff_files(a, b, opt);
    } catch (const crackkit::Error& e) {
      // An unreadable file, or two of different formats, is not "different":
      // exit 2, so scripts can tell.
      std::cerr << "crackdiff: error: " << e.message() << "\ncrackdiff: command: " << tool.command_line() << "\n";
      rc = 2;
      return;
    }
    if (r.same()) {
      if (tool.verbose()) std::cout << a << " " << b << ": same (" << r.kind << ")\n";
      return;
    }
    rc = 1;
    if (!tool.quiet()) std::cout << r.text(opt.tol);
  });
  return tool_rc != 0 ? tool_rc : rc;
}
