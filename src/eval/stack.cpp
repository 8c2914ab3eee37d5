#include "eval/stack.hpp"

#include <exception>

#include <pthread.h>

namespace imp {

StackLimit StackLimit::for_current_thread(std::size_t reserve) {
    StackLimit limit;
    pthread_attr_t attr;
    if (pthread_getattr_np(pthread_self(), &attr) != 0) return limit;
    void* low = nullptr;
    std::size_t size = 0;
    if (pthread_attr_getstack(&attr, &low, &size) == 0 && size > 2 * reserve)
        limit.limit_ = static_cast<const char*>(low) + reserve;
    pthread_attr_destroy(&attr);
    return limit;
}

namespace {

struct Job {
    const std::function<int()>* body;
    int result = 0;
    std::exception_ptr failure;   // rethrown on the calling thread
};

void* run_job(void* arg) {
    auto* job = static_cast<Job*>(arg);
    try {
        job->result = (*job->body)();
    } catch (...) {
        job->failure = std::current_exception();
    }
    return nullptr;
}

}  // namespace

int run_with_large_stack(const std::function<int()>& body, std::size_t bytes) {
    pthread_attr_t attr;
    if (pthread_attr_init(&attr) != 0) return body();
    Job job{&body, 0, nullptr};
    pthread_t thread;
    bool started = pthread_attr_setstacksize(&attr, bytes) == 0 &&
                   pthread_create(&thread, &attr, run_job, &job) == 0;
    pthread_attr_destroy(&attr);
    if (!started) return body();
    pthread_join(thread, nullptr);
    if (job.failure) std::rethrow_exception(job.failure);
    return job.result;
}

}  // namespace imp
