// glint's entry point: parse the command line, run one command, report errors in one place.

#include <exception>
#include <iostream>

#include "app/cli.h"
#include "app/commands.h"
#include "base/error.h"

int main(int argc, char** argv) {
    const glint::CommandLine cmd = glint::parse_command_line(argc, argv);
    if (cmd.exit_code) return *cmd.exit_code;
    try {
        if (cmd.render) return glint::run_render(*cmd.render);
        if (cmd.info) return glint::run_info(*cmd.info);
        if (cmd.bench) return glint::run_bench(*cmd.bench);
        if (cmd.check) return glint::run_check(*cmd.check);
        if (cmd.merge) return glint::run_merge(*cmd.merge);
        return 2;
    } catch (const glint::UsageError& e) {
        std::cerr << "glint: error: " << e.what() << '\n';
        return 2;
    } catch (const glint::Error& e) {
        std::cerr << "glint: error: " << e.what() << '\n';
        return 1;
    } catch (const std::bad_alloc&) {
        std::cerr << "glint: error: out of memory\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "glint: internal error: " << e.what() << '\n';
        return 1;
    }
}
