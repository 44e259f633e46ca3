#include "plot_script.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>

extern char **environ;

namespace dpc::sim {

bool run_plot_script(const std::string &script, const std::vector<std::string> &args, std::string &command) {
    const char *python = std::getenv("DPC_PYTHON");
    std::vector<std::string> words = {python != nullptr ? python : DPC_PYTHON, script};
    words.insert(words.end(), args.begin(), args.end());
    command.clear();
    std::vector<char *> argv;
    for (std::string &w : words) {
        command += (command.empty() ? "" : " ") + w;
        argv.push_back(w.data());
    }
    argv.push_back(nullptr);
    pid_t pid = 0;
    int status = 0;
    return posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ) == 0 && waitpid(pid, &status, 0) == pid &&
           WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace dpc::sim
