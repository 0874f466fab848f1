#include "PostingSink.h"

void notifyPostings(CMOOSApp& app, const Postings& posts) {
  for (const Posting& p : posts) {
    if (p.is_double)
      app.Notify(p.var, p.dval, p.aux);
    else
      app.Notify(p.var, p.sval, p.aux);
  }
}
