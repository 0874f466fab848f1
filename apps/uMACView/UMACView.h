// uMACView (users guide 90.2) as a page of the viewers' server kind: the appcast panes of
// pMarineViewer's page (nodes, apps, the report) filling the window, served on
// http://127.0.0.1:<http_port>/ (src/web). Appcasts are requested as uMAC requests them
// (ViewerRequests, by refresh mode); the page's picks and refresh mode come back over its
// WebSocket and are carried out on the app thread.
#pragma once

#include <map>
#include <memory>
#include <ostream>
#include <string>

#include "AppCastingMOOSApp.h"
#include "MacViewPanes.h"
#include "PageInbox.h"
#include "PageMessage.h"
#include "ViewerRequests.h"
#include "WebServer.h"

class UMACView : public AppCastingMOOSApp {
 public:
  UMACView();
  ~UMACView() override;
  void PrintHelp(std::ostream& out) const override;
  int httpPort() const { return server_ ? server_->port() : 0; }
  const MacViewPanes& Panes() const { return panes_; }
  void handlePageMessage(uint64_t client, const PageMessage& m);

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;
  void OnQuit() override;

 private:
  std::string helloJson() const;
  std::string settingsJson() const;

  MacViewPanes panes_;
  std::unique_ptr<ViewerRequests> requests_;
  PageInbox inbox_;  // before server_: it outlives the server thread that fills it
  std::unique_ptr<WebServer> server_;
  bool changed_ = true;
  double last_sent_ = 0;

  // Configuration (Listing 90.50).
  std::string http_bind_ = "127.0.0.1";
  int http_port_ = 9091;
  std::string refresh_mode_ = "events";
  std::string content_mode_ = "appcast";
  std::string appcast_color_scheme_ = "indigo", realmcast_color_scheme_ = "hillside";
  double infocast_height_ = 70;
  std::map<std::string, std::string> ui_;  // font sizes and realmcast switches, accepted
};
