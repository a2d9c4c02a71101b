// Writers write only regular files (util/AtomicFile, util/ResultFolder): a device, a FIFO or a
// folder given as a file is refused with one line naming it and left as it was; a symbolic link
// is written through (its target replaced, the link kept); a link to a FIFO or to nothing is refused.
#include "util/AtomicFile.h"
#include "util/ResultFolder.h"

#include "io/ModelError.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace catenary;

namespace {

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("catenary-special-target-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

bool isFifo(const fs::path& p) {
    struct stat st {};
    return ::lstat(p.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
}

// The IoError's message of writing `file`, "" when it was written.
std::string refusal(const fs::path& file) {
    try {
        writeFileAtomically(file, "content\n");
    } catch (const IoError& e) {
        return e.what();
    }
    return "";
}

// The stdout and stderr of catenary-cli and its exit code.
std::pair<int, std::string> cli(const std::string& args) {
    const std::string cmd = std::string(CATENARY_CLI_PATH) + " " + args + " 2>&1";
    FILE* pipe = ::popen(cmd.c_str(), "r");
    std::string out;
    std::array<char, 4096> buf{};
    std::size_t n = 0;
    while (pipe != nullptr && (n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) {
        out.append(buf.data(), n);
    }
    const int status = pipe != nullptr ? ::pclose(pipe) : -1;
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

} // namespace

TEST(SpecialTarget, AFifoIsRefusedAndStaysAFifo) {
    const fs::path dir = scratch("fifo");
    const fs::path fifo = dir / "out.pdf";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    const std::string message = refusal(fifo); // would block forever if it were opened
    EXPECT_NE(message.find(fifo.string()), std::string::npos) << message;
    EXPECT_NE(message.find("a FIFO, not a regular file"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos);
    EXPECT_TRUE(isFifo(fifo));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1); // no temporary left
}

TEST(SpecialTarget, DevNullIsRefused) {
    const std::string message = refusal("/dev/null");
    EXPECT_NE(message.find("cannot write /dev/null: it is a character device"), std::string::npos) << message;
    struct stat st {};
    ASSERT_EQ(::lstat("/dev/null", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(SpecialTarget, AFolderGivenAsAFileIsRefused) {
    const fs::path dir = scratch("folder");
    fs::create_directory(dir / "x.dxf");
    EXPECT_NE(refusal(dir / "x.dxf").find("it is a folder"), std::string::npos);
    EXPECT_TRUE(fs::is_directory(dir / "x.dxf"));
}

TEST(SpecialTarget, ASymbolicLinkIsWrittenThroughAndStaysALink) {
    const fs::path dir = scratch("link");
    fs::create_directory(dir / "real");
    std::ofstream(dir / "real" / "target.csv") << "old\n";
    fs::create_symlink("real/target.csv", dir / "link.csv"); // relative, as ln -s makes them
    EXPECT_EQ(refusal(dir / "link.csv"), "");
    EXPECT_TRUE(fs::is_symlink(dir / "link.csv"));
    EXPECT_EQ(fs::read_symlink(dir / "link.csv"), fs::path("real/target.csv"));
    EXPECT_EQ(slurp(dir / "real" / "target.csv"), "content\n");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir / "real"), fs::directory_iterator()), 1);
}

TEST(SpecialTarget, LinksToAFifoOrToNothingAreRefusedAndKept) {
    const fs::path dir = scratch("bad-links");
    ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0644), 0);
    fs::create_symlink(dir / "fifo", dir / "to-fifo.png");
    fs::create_symlink(dir / "missing", dir / "dangling.png");
    EXPECT_NE(refusal(dir / "to-fifo.png").find("a symbolic link to a FIFO"), std::string::npos);
    EXPECT_NE(refusal(dir / "dangling.png").find("a symbolic link to a missing file"), std::string::npos);
    EXPECT_TRUE(fs::is_symlink(dir / "to-fifo.png"));
    EXPECT_TRUE(fs::is_symlink(dir / "dangling.png"));
    EXPECT_TRUE(isFifo(dir / "fifo"));
    EXPECT_FALSE(fs::exists(dir / "missing"));
}

TEST(SpecialTarget, AResultFolderThatIsAFifoIsRefused) {
    const fs::path dir = scratch("folder-fifo");
    ASSERT_EQ(::mkfifo((dir / "out").c_str(), 0644), 0);
    try {
        replaceFolder(dir / "out", {{"summary.json", "{}"}}, [](std::string_view n) { return n == "summary.json"; },
                      "summary.json");
        FAIL() << "a FIFO was replaced";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("is not a folder (it is a FIFO"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(isFifo(dir / "out"));
}

TEST(SpecialTarget, TheCliRefusesAFifoAsReportOrResultFolder) {
    const fs::path dir = scratch("cli");
    ASSERT_EQ(::mkfifo((dir / "report.pdf").c_str(), 0644), 0);
    ASSERT_EQ(::mkfifo((dir / "results").c_str(), 0644), 0);
    const std::string model = std::string(CATENARY_SOURCE_DIR) + "/samples/model-problem-1.json";
    std::vector<std::string> commands = {"static " + model + " --out " + (dir / "results").string()};
#ifdef CATENARY_CLI_HAS_REPORT // a build without the desktop application has no report command
    commands.push_back("report " + model + " --out " + (dir / "report.pdf").string());
#endif
    for (const std::string& args : commands) {
        const auto [code, out] = cli(args);
        EXPECT_NE(code, 0) << args;
        EXPECT_NE(out.find("FIFO"), std::string::npos) << args << ": " << out;
        if (args.starts_with("report")) {
            EXPECT_NE(out.find("not a regular file"), std::string::npos) << out;
        }
    }
    EXPECT_TRUE(isFifo(dir / "report.pdf"));
    EXPECT_TRUE(isFifo(dir / "results"));
}
