#include "ViewerPage.h"

#include "PageAssets.h"

std::string viewerPage(const std::string& title, const std::string& head_end,
                       const std::string& body_end) {
  const PageAsset* a = findPageAsset("/index.html");
  std::string html = a ? std::string(a->body) : std::string("<html><body></body></html>");
  const std::string own_title = "<title>pMarineViewer</title>";
  if (const size_t at = html.find(own_title); at != std::string::npos)
    html.replace(at, own_title.size(), "<title>" + title + "</title>");
  const size_t head = html.find("</head>");
  html.insert(head == std::string::npos ? 0 : head, head_end);
  const size_t body = html.rfind("</body>");
  html.insert(body == std::string::npos ? html.size() : body, body_end);
  return html;
}
