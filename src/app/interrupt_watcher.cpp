#include "app/interrupt_watcher.h"

#include <pthread.h>
#include <csignal>
#include <ctime>

namespace glint {
namespace {

sigset_t interrupt_signals() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    return set;
}

}  // namespace

InterruptWatcher::InterruptWatcher() {
    const sigset_t set = interrupt_signals();
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    waiter_ = std::jthread([this, set](std::stop_token stop) {
        // Wake up every 50 ms to notice our own destruction; a signal ends the wait at once.
        const timespec timeout{0, 50'000'000};
        while (!stop.stop_requested()) {
            const int sig = sigtimedwait(&set, nullptr, &timeout);
            if (sig > 0) {
                signal_ = sig;
                source_.request_stop();
                return;
            }
        }
    });
}

InterruptWatcher::~InterruptWatcher() {
    waiter_.request_stop();
    waiter_.join();
    const sigset_t set = interrupt_signals();
    pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
}

}  // namespace glint
