#include "server/net/static_files.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include <gtest/gtest.h>

#include "server/net/mime_types.hpp"
#include "server/net/server.hpp"
#include "tests/support/http/http_client.hpp"

namespace hamr::server::net {
namespace {

namespace fs = std::filesystem;
using test_http::HttpClient;

void write_file(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// A web root with a few files, and a secret beside it that symlinks inside
// the root point to.
class StaticFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    base_ = fs::temp_directory_path() /
            ("hamr-static-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(base_);
    root_ = base_ / "web";
    write_file(root_ / "index.html", "<html>index</html>");
    write_file(root_ / "app.js", "console.log(1);");
    write_file(root_ / "style.css", "body{}");
    write_file(root_ / "sub" / "page.html", "<p>page</p>");
    write_file(root_ / "sub" / "index.html", "<p>sub index</p>");
    write_file(base_ / "secret" / "secret.txt", "top secret");
    fs::create_symlink(base_ / "secret" / "secret.txt", root_ / "link.txt");
    fs::create_directory_symlink(base_ / "secret", root_ / "linkdir");
    fs::create_symlink(root_ / "app.js", root_ / "alias.js");

    files_ = std::make_shared<StaticFiles>(root_);
    ServerOptions options;
    options.port = 0;
    options.threads = 1;
    auto files = files_;
    server_ = std::make_unique<Server>(
        options, Handlers{[files](const Request& request) { return files->serve(request); }, {}},
        hub_);
    const auto bound = server_->start();
    ASSERT_TRUE(bound.has_value()) << bound.error();
    port_ = bound->port();
  }

  void TearDown() override {
    server_->stop();
    fs::remove_all(base_);
  }

  test_http::HttpResponse get(const std::string& target, const std::string& method = "GET",
                              std::vector<std::pair<std::string, std::string>> headers = {}) {
    HttpClient client("127.0.0.1", port_);
    auto response = client.request(method, target, {}, headers);
    EXPECT_TRUE(response.has_value()) << target << ": " << response.error();
    return response.value_or(test_http::HttpResponse{});
  }

  void expect_refused(const std::string& target) {
    const auto response = get(target);
    EXPECT_TRUE(response.status == 404 || response.status == 400)
        << target << " -> " << response.status;
    EXPECT_EQ(response.body.find("top secret"), std::string::npos) << target;
  }

  fs::path base_;
  fs::path root_;
  std::shared_ptr<StaticFiles> files_;
  EventHub hub_;
  std::unique_ptr<Server> server_;
  unsigned short port_ = 0;
};

TEST_F(StaticFilesTest, RootServesIndexWithCachingHeaders) {
  const auto response = get("/");
  EXPECT_EQ(response.status, 200);
  EXPECT_EQ(response.body, "<html>index</html>");
  EXPECT_EQ(response.header("Content-Type"), "text/html; charset=utf-8");
  EXPECT_EQ(response.header("Content-Length"), "18");
  EXPECT_EQ(response.header("Cache-Control"), "no-cache");
  EXPECT_FALSE(response.header("ETag").empty());
  EXPECT_NE(response.header("Last-Modified").find("GMT"), std::string::npos);
}

TEST_F(StaticFilesTest, TypesFollowTheExtension) {
  EXPECT_EQ(get("/app.js").header("Content-Type"), "text/javascript; charset=utf-8");
  EXPECT_EQ(get("/style.css").header("Content-Type"), "text/css; charset=utf-8");
  EXPECT_EQ(get("/sub/page.html").body, "<p>page</p>");
  EXPECT_EQ(mime_type("a/b/logo.SVG"), "image/svg+xml");
  EXPECT_EQ(mime_type("data.json"), "application/json");
  EXPECT_EQ(mime_type("README"), "application/octet-stream");
  EXPECT_EQ(mime_type("x.unknownext"), "application/octet-stream");
}

TEST_F(StaticFilesTest, DirectoryServesItsIndex) {
  EXPECT_EQ(get("/sub/").body, "<p>sub index</p>");
  EXPECT_EQ(get("/sub").body, "<p>sub index</p>");
}

TEST_F(StaticFilesTest, ClientRoutesWithoutExtensionGetIndex) {
  const auto response = get("/matches/7?tab=robots");
  EXPECT_EQ(response.status, 200);
  EXPECT_EQ(response.body, "<html>index</html>");
}

TEST_F(StaticFilesTest, MissingFilesAndApiPathsAre404) {
  EXPECT_EQ(get("/missing.js").status, 404);
  const auto api = get("/api/v1/unknown");
  EXPECT_EQ(api.status, 404);
  EXPECT_NE(api.body.find("route.not_found"), std::string::npos);
  EXPECT_EQ(get("/api").status, 404);
}

TEST_F(StaticFilesTest, HeadHasLengthButNoBody) {
  const auto response = get("/app.js", "HEAD");
  EXPECT_EQ(response.status, 200);
  EXPECT_EQ(response.header("Content-Length"), "15");
  EXPECT_TRUE(response.body.empty());
}

TEST_F(StaticFilesTest, MatchingETagIsNotModified) {
  const auto first = get("/app.js");
  const auto second = get("/app.js", "GET", {{"If-None-Match", first.header("ETag")}});
  EXPECT_EQ(second.status, 304);
  EXPECT_TRUE(second.body.empty());
  EXPECT_EQ(second.header("ETag"), first.header("ETag"));
}

TEST_F(StaticFilesTest, OtherMethodsAre405) {
  const auto response = get("/app.js", "POST");
  EXPECT_EQ(response.status, 405);
  EXPECT_EQ(response.header("Allow"), "GET, HEAD");
}

TEST_F(StaticFilesTest, PathsCannotEscapeTheRoot) {
  expect_refused("/../secret/secret.txt");
  expect_refused("/sub/../../secret/secret.txt");
  expect_refused("/%2e%2e/secret/secret.txt");
  expect_refused("/%2E%2E/secret/secret.txt");
  expect_refused("/..%2fsecret%2fsecret.txt");
  expect_refused("/sub%2f..%2f..%2fsecret%2fsecret.txt");
  expect_refused("/..%5csecret%5csecret.txt");
  expect_refused("/sub\\..\\..\\secret\\secret.txt");
  expect_refused("//secret/secret.txt");
  expect_refused("/%00");
  expect_refused("/.hidden");
  expect_refused("/link.txt");
  expect_refused("/linkdir/secret.txt");
  expect_refused("/linkdir");
}

TEST_F(StaticFilesTest, SymlinksInsideTheRootAreServed) {
  EXPECT_EQ(get("/alias.js").body, "console.log(1);");
}

TEST_F(StaticFilesTest, MissingRootServesNothing) {
  StaticFiles none(base_ / "does-not-exist");
  Request request;
  request.message.method(boost::beast::http::verb::get);
  request.message.target("/");
  EXPECT_EQ(none.serve(request).result(), boost::beast::http::status::not_found);
}

}  // namespace
}  // namespace hamr::server::net
