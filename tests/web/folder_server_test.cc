#include "laserslam/web/folder_server.h"

#include <gtest/gtest.h>

#include "laserslam/web/folder_files.h"
#include "laserslam/web/http_library.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

// A served folder with a run in it, and a secret beside it that must stay unreachable.
class FolderServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(outside_.path() / "served" / "run1");
    testing::write_text_file(outside_ / "secret.txt", "secret");
    testing::write_text_file(root() / "run1" / "report.html", "<html>run1</html>");
    testing::write_text_file(root() / "run1" / "metrics.json", "{\"scans\": 3}\n");
    std::filesystem::create_symlink(outside_ / "secret.txt", root() / "run1" / "link.txt");
    server_ = std::make_unique<FolderServer>(root(), "127.0.0.1", 0);
    server_->start();
  }
  std::filesystem::path root() const { return outside_.path() / "served"; }
  // A raw request line, as a browser or curl --path-as-is would send it.
  int status_of(const std::string& method, const std::string& target, std::string* body = nullptr) {
    httplib::Client client("127.0.0.1", server_->port());
    httplib::Request request;
    request.method = method;
    request.path = target;
    const httplib::Result result = client.send(request);
    if (!result) return -1;
    if (body != nullptr) *body = result->body;
    return result->status;
  }

  testing::TemporaryDirectory outside_;
  std::unique_ptr<FolderServer> server_;
};

TEST_F(FolderServerTest, ServesTheFilesOfTheFolder) {
  std::string body;
  EXPECT_EQ(status_of("GET", "/run1/report.html", &body), 200);
  EXPECT_EQ(body, "<html>run1</html>");
  EXPECT_EQ(status_of("GET", "/run1/metrics.json", &body), 200);
  EXPECT_EQ(status_of("GET", "/run1/", &body), 200);  // a run folder shows its report
  EXPECT_EQ(body, "<html>run1</html>");
  EXPECT_EQ(status_of("GET", "/", &body), 200);  // the index links the reports
  EXPECT_NE(body.find("run1/report.html"), std::string::npos);
  EXPECT_EQ(status_of("GET", "/run1/missing.png"), 403);
}

TEST_F(FolderServerTest, RefusesPathsThatLeaveTheFolder) {
  std::string body;
  for (const std::string target :
       {"/../secret.txt", "/run1/../../secret.txt", "/%2e%2e/secret.txt", "/..%2fsecret.txt",
        "/run1/%2e%2e/%2e%2e/secret.txt", "/run1/link.txt"}) {
    EXPECT_EQ(status_of("GET", target, &body), 403) << target;
    EXPECT_EQ(body.find("secret"), std::string::npos) << target;
  }
  // An absolute path is a path below the folder, which holds no /etc.
  const std::string absolute = (outside_ / "secret.txt").string();
  EXPECT_EQ(status_of("GET", absolute, &body), 403);
  EXPECT_EQ(status_of("GET", "/" + absolute, &body), 403);
  EXPECT_EQ(status_of("GET", "//etc/passwd", &body), 403);
}

TEST_F(FolderServerTest, IsReadOnly) {
  for (const std::string method : {"POST", "PUT", "DELETE", "PATCH"}) {
    EXPECT_EQ(status_of(method, "/run1/report.html"), 405) << method;
  }
  EXPECT_EQ(testing::read_text_file(root() / "run1" / "report.html"), "<html>run1</html>");
}

TEST(ResolveInFolder, NamesOnlyFilesBelowTheRoot) {
  const testing::TemporaryDirectory root;
  testing::write_text_file(root / "a.txt", "a");
  EXPECT_EQ(resolve_in_folder(root.path(), "/a.txt"), std::filesystem::canonical(root / "a.txt"));
  EXPECT_FALSE(resolve_in_folder(root.path(), "a.txt"));  // not a request path
  EXPECT_FALSE(resolve_in_folder(root.path(), "/../a.txt"));
  EXPECT_FALSE(resolve_in_folder(root.path(), std::string("/a.txt\0x", 8)));
}

}  // namespace
}  // namespace laserslam
