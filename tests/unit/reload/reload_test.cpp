// SPDX-License-Identifier: MIT
// Hot reload: atomic swaps under concurrent evaluation, broken then fixed edits, rename-style saves,
// interface changes. No timed assertions: waits are bounded poll loops on a condition.
#include "support/files.hpp"

#include <fuzzy/fuzzy.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;
using namespace fuzzy;
using namespace std::chrono_literals;

namespace {

using ::fuzzy::test::read_file;

const std::string tipper = read_file(fs::path(FUZZY_SOURCE_DIR) / "rules" / "tipper.fcl");

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

// The tipper with the 'average' tip peaking elsewhere: same interface, another value at (3, 7).
// k = 1..7 (k = 3 is the original peak at 15, so it is skipped).
std::string variant(int k) {
    if (k >= 3) ++k;
    return replaced(tipper, "TERM average  := (10, 0) (15, 1) (20, 0);",
                    "TERM average  := (10, 0) (" + std::to_string(12 + k) + ", 1) (20, 0);");
}

double value_of(const std::string& text) {
    SourceManager sources;
    DiagnosticBag diags;
    auto engine = load_string(text, "reference.fcl", sources, diags);
    EXPECT_TRUE(engine.has_value());
    if (!engine) return std::nan("");
    Workspace ws(*engine);
    double in[] = {3, 7}, out[1];
    evaluate(*engine, in, out, ws);
    return out[0];
}

double value_of(const ReloadingEngine& reloading) {
    const auto engine = reloading.acquire();
    Workspace ws(*engine);
    double in[] = {3, 7}, out[1];
    evaluate(*engine, in, out, ws);
    return out[0];
}

// A fresh folder per test, removed at the end.
class TempDir {
public:
    TempDir() {
        static std::atomic<int> counter{0};
        path_ = fs::temp_directory_path() /
                ("fuzzy_reload_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        fs::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    [[nodiscard]] const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

void write_in_place(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
}

// What many editors do: write a new file next to it, then rename it over the old one.
void write_by_rename(const fs::path& path, const std::string& text) {
    const fs::path tmp = path.string() + ".tmp~";
    write_in_place(tmp, text);
    fs::rename(tmp, path);
}

// Waits (at most ~20 s) until `condition` holds; the assertion is on the condition, not on time.
bool eventually(const std::function<bool()>& condition) {
    for (int i = 0; i < 4000; ++i) {
        if (condition()) return true;
        std::this_thread::sleep_for(5ms);
    }
    return condition();
}

// Records the callback's events, thread-safely.
struct Events {
    std::mutex mutex;
    std::vector<ReloadEvent> items;
    std::function<void(const ReloadEvent&)> callback() {
        return [this](const ReloadEvent& e) {
            std::lock_guard lock(mutex);
            items.push_back(e);
        };
    }
    bool any(ReloadStatus status) {
        std::lock_guard lock(mutex);
        for (const auto& e : items)
            if (e.status == status) return true;
        return false;
    }
    ReloadEvent last() {
        std::lock_guard lock(mutex);
        return items.empty() ? ReloadEvent{} : items.back();
    }
};

} // namespace

TEST(Reload, LoadsAndEvaluates) {
    TempDir dir;
    const fs::path file = dir.path() / "tipper.fcl";
    write_in_place(file, tipper);
    ReloadingEngine engine(file.string());
    EXPECT_EQ(engine.generation(), 1u);
    EXPECT_EQ(engine.path(), file.string());
    EXPECT_NEAR(value_of(engine), 11.7015706806, 1e-9);
    ReloadingEvaluator evaluator(engine);
    double in[] = {3, 7}, out[1];
    EXPECT_TRUE(evaluator.evaluate(in, out));
    EXPECT_NEAR(out[0], 11.7015706806, 1e-9);
    double wrong[3];
    EXPECT_FALSE(evaluator.evaluate(in, wrong)); // sizes are checked
    EXPECT_TRUE(std::isnan(wrong[0]));
}

TEST(Reload, FirstLoadFailureThrowsOrReports) {
    TempDir dir;
    const fs::path file = dir.path() / "broken.fcl";
    write_in_place(file, replaced(tipper, "IF service IS poor", "IF service IS pooor"));
    try {
        ReloadingEngine engine(file.string());
        ADD_FAILURE() << "expected LoadError";
    } catch (const LoadError& e) {
        EXPECT_NE(std::string(e.what()).find("error:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("pooor"), std::string::npos) << e.what();
    }
    std::string diagnostics;
    EXPECT_EQ(ReloadingEngine::open(file.string(), {}, diagnostics), nullptr);
    EXPECT_NE(diagnostics.find(file.string()), std::string::npos) << diagnostics;
    EXPECT_EQ(ReloadingEngine::open((dir.path() / "missing.fcl").string(), {}, diagnostics), nullptr);
    EXPECT_NE(diagnostics.find("missing.fcl"), std::string::npos) << diagnostics;
}

TEST(Reload, CheckNowWithoutWatcherThread) {
    TempDir dir;
    const fs::path file = dir.path() / "tipper.fcl";
    write_in_place(file, tipper);
    ReloadOptions options;
    options.poll_interval = 0ms;
    ReloadingEngine engine(file.string(), options);
    EXPECT_FALSE(engine.check_now()); // unchanged
    write_in_place(file, variant(1));
    EXPECT_TRUE(engine.check_now());
    EXPECT_EQ(engine.generation(), 2u);
    EXPECT_EQ(value_of(engine), value_of(variant(1)));
    EXPECT_FALSE(engine.check_now());
}

TEST(Reload, BrokenEditKeepsLastGoodEngineThenFixedEditLoads) {
    TempDir dir;
    const fs::path file = dir.path() / "tipper.fcl";
    write_in_place(file, tipper);
    Events events;
    ReloadOptions options;
    options.poll_interval = 10ms;
    options.on_reload = events.callback();
    ReloadingEngine engine(file.string(), options);
    const double good = value_of(engine);

    write_by_rename(file, replaced(tipper, "THEN tip IS cheap", "THEN tip IS cheep"));
    ASSERT_TRUE(eventually([&] { return events.any(ReloadStatus::failed); }));
    const ReloadEvent failed = events.last();
    EXPECT_EQ(failed.status, ReloadStatus::failed);
    EXPECT_EQ(failed.generation, 1u);
    EXPECT_NE(failed.message.find(file.string() + ":"), std::string::npos) << failed.message;
    EXPECT_NE(failed.message.find("cheep"), std::string::npos) << failed.message;
    EXPECT_EQ(engine.generation(), 1u);
    EXPECT_EQ(value_of(engine), good); // the last good engine still runs

    write_by_rename(file, variant(2));
    ASSERT_TRUE(eventually([&] { return engine.generation() == 2u; }));
    // The watcher publishes the new engine before it calls on_reload: wait for the event too.
    ASSERT_TRUE(eventually([&] { return events.last().generation == 2u; }));
    EXPECT_EQ(events.last().status, ReloadStatus::reloaded);
    EXPECT_EQ(value_of(engine), value_of(variant(2)));
}

TEST(Reload, RenameStyleSaveIsSeenByTheWatcher) {
    TempDir dir;
    const fs::path file = dir.path() / "tipper.fcl";
    write_in_place(file, tipper);
    for (const bool inotify : {true, false}) {
        ReloadOptions options;
        options.poll_interval = 10ms;
        options.use_inotify = inotify;
        write_by_rename(file, tipper);
        ReloadingEngine engine(file.string(), options);
        write_by_rename(file, variant(3));
        ASSERT_TRUE(eventually([&] { return engine.generation() == 2u; })) << "inotify " << inotify;
        EXPECT_EQ(value_of(engine), value_of(variant(3)));
        // Same size, same second: only the inode (or the content) tells them apart.
        write_by_rename(file, variant(4));
        ASSERT_TRUE(eventually([&] { return engine.generation() == 3u; })) << "inotify " << inotify;
        EXPECT_EQ(value_of(engine), value_of(variant(4)));
    }
}

TEST(Reload, InterfaceChangeIsRefusedUnlessAccepted) {
    TempDir dir;
    const fs::path file = dir.path() / "tipper.fcl";
    write_in_place(file, tipper);
    const std::string renamed = [] {
        std::string t = tipper;
        for (std::size_t at; (at = t.find("food")) != std::string::npos;) t.replace(at, 4, "meal");
        return t;
    }();

    {
        Events events;
        ReloadOptions options;
        options.poll_interval = 0ms;
        options.on_reload = events.callback();
        ReloadingEngine engine(file.string(), options);
        write_in_place(file, renamed);
        EXPECT_FALSE(engine.check_now());
        const ReloadEvent e = events.last();
        EXPECT_EQ(e.status, ReloadStatus::interface_refused);
        EXPECT_NE(e.message.find("inputs were 'service', 'food', now 'service', 'meal'"), std::string::npos)
            << e.message;
        EXPECT_EQ(engine.generation(), 1u);
        EXPECT_TRUE(engine.acquire()->find_input("food").has_value());
        write_in_place(file, tipper);
    }
    {
        Events events;
        ReloadOptions options;
        options.poll_interval = 0ms;
        options.accept_interface_change = true;
        options.on_reload = events.callback();
        ReloadingEngine engine(file.string(), options);
        ReloadingEvaluator evaluator(engine);
        write_in_place(file, renamed);
        EXPECT_TRUE(engine.check_now());
        EXPECT_EQ(events.last().status, ReloadStatus::interface_changed);
        EXPECT_TRUE(evaluator.refresh());
        EXPECT_TRUE(evaluator.engine().find_input("meal").has_value());
        EXPECT_FALSE(evaluator.engine().find_input("food").has_value());
    }
}

TEST(Reload, ConcurrentEvaluationSeesOldOrNewEngineNeverAMix) {
    TempDir dir;
    const fs::path file = dir.path() / "tipper.fcl";
    const std::string a = variant(1), b = variant(6);
    const double value_a = value_of(a), value_b = value_of(b);
    ASSERT_NE(value_a, value_b);
    write_in_place(file, a);

    ReloadOptions options;
    options.poll_interval = 1ms;
    ReloadingEngine engine(file.string(), options);

    std::atomic<bool> done{false};
    std::atomic<long> evaluations{0}, strangers{0};
    std::atomic<std::uint64_t> evaluated_generation{0}; // the newest generation some thread evaluated
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
        threads.emplace_back([&] {
            ReloadingEvaluator evaluator(engine);
            double in[] = {3, 7}, out[1];
            while (!done.load()) {
                evaluator.refresh();
                evaluator.evaluate(in, out);
                ++evaluations;
                std::uint64_t seen = evaluated_generation.load();
                while (seen < evaluator.generation() && !evaluated_generation.compare_exchange_weak(seen, evaluator.generation())) {
                }
                if (std::memcmp(&out[0], &value_a, sizeof(double)) != 0 &&
                    std::memcmp(&out[0], &value_b, sizeof(double)) != 0)
                    ++strangers;
            }
        });
    }
    // Rewrite the file many times, both ways; wait after each write until the watcher swapped it in.
    for (int i = 0; i < 40; ++i) {
        const std::string& text = i % 2 == 0 ? b : a;
        if (i % 4 < 2)
            write_by_rename(file, text);
        else
            write_in_place(file, text);
        const std::uint64_t want = static_cast<std::uint64_t>(i) + 2;
        // ... and until an evaluating thread has used the new engine. (No ASSERT: the threads must be joined.)
        const bool swapped = eventually([&] { return engine.generation() >= want; }) &&
                             eventually([&] { return evaluated_generation.load() >= want; });
        EXPECT_TRUE(swapped) << "write " << i;
        if (!swapped) break;
    }
    // Also check_now() racing with the watcher thread.
    for (int i = 0; i < 20; ++i) {
        write_in_place(file, i % 2 == 0 ? b : a);
        engine.check_now();
    }
    done = true;
    for (auto& t : threads) t.join();
    EXPECT_EQ(strangers.load(), 0);
    EXPECT_GT(evaluations.load(), 0);
    EXPECT_GE(engine.generation(), 41u);
    EXPECT_EQ(value_of(engine), value_a); // the last write
}
