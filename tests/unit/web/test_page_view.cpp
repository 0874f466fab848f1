// The view a page reports, and the view a snapshot is rendered in: asked for in the query,
// else the page's at the snapshot's size.
#include <boost/test/unit_test.hpp>

#include "PageView.h"

namespace {

HttpRequest snapshotRequest(const std::string& query) {
  HttpRequest r;
  r.method = "GET";
  r.path = "/snapshot.png";
  r.target = r.path + "?" + query;
  r.query = parseQuery(query);
  return r;
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_view_message_gives_the_pages_view_and_size) {
  auto p = pageViewOf(
      {{"t", "view"}, {"cx", "10"}, {"cy", "-5"}, {"mpp", "0.25"}, {"w", "1200"}, {"h", "800"}});
  BOOST_REQUIRE(p);
  BOOST_TEST(p->view.cx == 10);
  BOOST_TEST(p->view.cy == -5);
  BOOST_TEST(p->view.mpp == 0.25);
  BOOST_TEST(p->w == 1200);
  BOOST_TEST(p->h == 800);
}

BOOST_AUTO_TEST_CASE(a_view_message_without_a_positive_scale_is_refused) {
  BOOST_TEST(!pageViewOf({{"cx", "10"}, {"cy", "-5"}}));
  BOOST_TEST(!pageViewOf({{"cx", "10"}, {"cy", "-5"}, {"mpp", "0"}}));
  BOOST_TEST(!pageViewOf({{"cx", "x"}, {"cy", "-5"}, {"mpp", "1"}}));
}

BOOST_AUTO_TEST_CASE(the_pages_view_at_another_size_shows_the_same_area) {
  PageView p{SceneView{0, 0, 0.5}, 1000, 500};
  // Half as wide: twice the metres per pixel, so the page's width still fits.
  BOOST_TEST(p.at(500, 500).mpp == 1.0);
  BOOST_TEST(p.at(2000, 1000).mpp == 0.25);
  // A page that gave no size keeps its scale.
  BOOST_TEST((PageView{SceneView{0, 0, 0.5}, 0, 0}.at(300, 300).mpp == 0.5));
}

BOOST_AUTO_TEST_CASE(a_snapshot_is_800_by_600_unless_asked_within_16_to_4096) {
  const SnapshotAsk plain = snapshotAsk(snapshotRequest(""), std::nullopt);
  BOOST_TEST(plain.w == 800);
  BOOST_TEST(plain.h == 600);
  BOOST_TEST(!plain.view);
  const SnapshotAsk big = snapshotAsk(snapshotRequest("w=10000&h=3"), std::nullopt);
  BOOST_TEST(big.w == 4096);
  BOOST_TEST(big.h == 16);
  const SnapshotAsk bad = snapshotAsk(snapshotRequest("w=wide&h=inf"), std::nullopt);
  BOOST_TEST(bad.w == 800);
  BOOST_TEST(bad.h == 600);
}

BOOST_AUTO_TEST_CASE(a_snapshot_takes_the_view_asked_for_before_the_pages) {
  const PageView page{SceneView{1, 2, 1}, 400, 300};
  const SnapshotAsk asked = snapshotAsk(snapshotRequest("cx=50&cy=60&mpp=2"), page);
  BOOST_REQUIRE(asked.view);
  BOOST_TEST(asked.view->cx == 50);
  BOOST_TEST(asked.view->mpp == 2);
  const SnapshotAsk paged = snapshotAsk(snapshotRequest("w=800&h=600&mpp=-1"), page);
  BOOST_REQUIRE(paged.view);
  BOOST_TEST(paged.view->cx == 1);
  BOOST_TEST(paged.view->mpp == 0.5);
}
