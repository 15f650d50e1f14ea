// journal_writer FILE COUNT: adds COUNT grasps to the journal FILE (cancelling every seventh), and after each
// change writes "ACK <grasps kept>" to stdout, as graspd answers the tool. Traced by the power-loss test in
// journal_test.cpp, which checks that no acknowledgement comes before the journal's sync.
#include <grasp/teaching/journal.hpp>

#include <string>

#include <unistd.h>

int main(int argc, char** argv) {
    if (argc != 3) return 2;
    grasp::teaching::Journal journal(argv[1]);
    const int count = std::stoi(argv[2]);
    for (int i = 0; i < count; ++i) {
        grasp::teaching::TaughtGrasp grasp;
        grasp.candidate.method_type = 2;
        grasp.candidate.gripper_type = 1;
        grasp.candidate.gripper_parameters = {125, 0.085, 0.14, 0.11, 0.14};
        grasp.candidate.pose.position = {0.001 * i, 0.01, 0.02};
        journal.add(grasp);
        if (i % 7 == 6) journal.remove_last();
        const std::string ack = "ACK " + std::to_string(journal.grasps().size()) + "\n";
        if (::write(STDOUT_FILENO, ack.data(), ack.size()) != static_cast<ssize_t>(ack.size())) return 1;
    }
    return 0;
}
