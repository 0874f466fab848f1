#include "DBCore.h"

#include <algorithm>

#include "LockStepProtocol.h"
#include "MBUtils.h"
#include "MOOSTime.h"
#include "WildcardMatch.h"
#include "WireCodec.h"

namespace moos::db {
namespace {

CMOOSMsg dbMessage(char msg_type, char data_type, double now) {
  CMOOSMsg m;
  m.m_cMsgType = msg_type;
  m.m_cDataType = data_type;
  m.m_dfTime = now;
  return m;
}

bool isDataType(char t) { return t == MOOS_DOUBLE || t == MOOS_STRING || t == MOOS_BINARY_STRING; }

}  // namespace

DBCore::DBCore(DBCoreOptions options) : options_(std::move(options)) {
  if (options_.lockstep) {
    lockstep_ =
        std::make_unique<LockStepSchedule>(options_.lockstep->wait_for, kStepStatusPeriodNs);
    options_.clock = [this] { return stepTime(); };
  }
  if (!options_.clock) options_.clock = [] { return MOOSLocalTime(); };
  if (!options_.log) options_.log = [](const std::string&) {};
  db_name_ = "MOOSDB_" + options_.community;
  start_time_ = clockNow();
  // Publish the DB_* variables at once so they exist, typed, before any client asks.
  publishStatus();
  if (lockstep_ && lockstep_->missing().empty()) lockStepStart();
}

DBCore::~DBCore() = default;

DBVariable& DBCore::variable(const std::string& name) {
  auto it = vars_.find(name);
  if (it == vars_.end()) it = vars_.emplace(name, std::make_unique<DBVariable>(name)).first;
  return *it->second;
}

// O(n log n) in the number of variables: only summaries and requests sort.
std::vector<DBVariable*> DBCore::sortedVariables() {
  std::vector<DBVariable*> out;
  out.reserve(vars_.size());
  for (auto& [name, v] : vars_) out.push_back(v.get());
  std::sort(out.begin(), out.end(),
            [](const DBVariable* a, const DBVariable* b) { return a->name < b->name; });
  return out;
}

std::vector<DBClient*> DBCore::clientsNewestFirst() const {
  if (lockstep_) return scheduledNewestFirst();
  std::vector<DBClient*> out;
  for (auto it = clients_.rbegin(); it != clients_.rend(); ++it) out.push_back(it->second.get());
  return out;
}

const DBClient* DBCore::client(ClientId id) const {
  auto it = clients_.find(id);
  return it == clients_.end() ? nullptr : it->second.get();
}

void DBCore::markDirty(DBClient& c) {
  if (c.dirty) return;
  c.dirty = true;
  dirty_.push_back(c.id);
}

void DBCore::takeDirty(std::vector<ClientId>& out) {
  for (ClientId id : dirty_) {
    auto it = clients_.find(id);
    if (it == clients_.end()) continue;
    it->second->dirty = false;
    out.push_back(id);
  }
  dirty_.clear();
}

void DBCore::takeReady(ClientId id, OutboundBatch& out) {
  auto it = clients_.find(id);
  if (it != clients_.end()) it->second->outbox.takeReady(out);
}

void DBCore::takeReady(ClientId id, std::string& out) {
  OutboundBatch batch;
  takeReady(id, batch);
  out += batch.flatten();
}

void DBCore::takeCutOff(std::vector<std::pair<ClientId, std::string>>& out) {
  for (auto& entry : cut_off_) out.push_back(std::move(entry));
  cut_off_.clear();
}

DBCore::Admission DBCore::admit(const std::vector<CMOOSMsg>& handshake) {
  Admission result;
  const double t = clockNow();
  auto refuse = [&](std::string why) {
    CMOOSMsg poison = dbMessage(MOOS_POISON, MOOS_STRING, t);
    poison.m_sVal = why;
    result.poison_packet = wire::encodePacket(std::vector<CMOOSMsg>{poison});
    result.refusal = std::move(why);
    return result;
  };
  if (handshake.empty()) return refuse("Failed to read receive client's name");
  const CMOOSMsg& hello = handshake.front();
  const std::string& name = hello.m_sVal;
  // The original accepts an empty name, but such a client can never subscribe (spec §4.2).
  if (name.empty()) return refuse("A client must have a non-empty name");
  for (const auto& [id, c] : clients_)
    if (c->name == name) return refuse("A client of this name (\"" + name + "\") already exists");

  const ClientId id = next_id_++;
  auto c = std::make_unique<DBClient>(id, name, MOOSStrCmp(hello.m_sKey, "asynchronous"));
  c->pacing = options_.response.secondsFor(name);
  CMOOSMsg welcome = dbMessage(MOOS_WELCOME, MOOS_DOUBLE, t);
  welcome.m_dfVal = t - hello.m_dfTime;
  welcome.m_sVal = "asynchronous";
  welcome.m_sSrcAux = "hostname=" + options_.hostname;
  if (lockstep_) welcome.m_sSrcAux += std::string(",") + lockstep::kWelcomeToken + "=true";
  welcome.m_sOriginatingCommunity = options_.community;
  c->outbox.addPacket(welcome);
  markDirty(*c);
  clients_.emplace(id, std::move(c));
  // In lock-step a participant is announced when it enters the schedule, a passive client
  // never (DBLockStep.cpp).
  if (!lockstep_) post("DB_EVENT", "connected=" + name);
  result.id = id;
  return result;
}

void DBCore::disconnect(ClientId id) {
  auto it = clients_.find(id);
  if (it == clients_.end()) return;
  DBClient* c = it->second.get();
  // O(variables x subscribers): disconnects are rare next to notifications.
  for (auto& [name, v] : vars_)
    std::erase_if(v->subs, [c](const Subscription& s) { return s.client == c; });
  if (!c->filters.empty()) ++filter_generation_;
  const std::string name = c->name;
  const bool announce = lockstep_ ? lockstep_->remove(id) && !lockstep_->halted() : true;
  clients_.erase(it);
  if (announce) post("DB_EVENT", "disconnected=" + name);
  if (lockstep_) runRounds();  // its tick may have been the last one the round waited for
}

void DBCore::handlePacket(ClientId id, std::span<CMOOSMsg> messages) {
  handlePacket(id, messages, options_.clock());
}

void DBCore::handlePacket(ClientId id, std::span<CMOOSMsg> messages, double now) {
  auto it = clients_.find(id);
  if (it == clients_.end()) return;
  // A lock-step clock may have moved since the server read it for this batch.
  if (lockstep_) now = stepTime();
  // Everything this packet causes is stamped with one reading of the clock.
  packet_time_ = now;
  struct Reset {
    double& t;
    ~Reset() { t = -1; }
  } reset{packet_time_};
  DBClient& c = *it->second;
  const double t = now;
  size_t first = 0;
  // Only a leading TIMING is a heartbeat (spec §6.2); the echo leads its own packet and
  // whatever mail follows joins it.
  if (c.async && !messages.empty() && messages.front().m_cMsgType == MOOS_TIMING) {
    CMOOSMsg& timing = messages.front();
    // In lock-step both ends read the lock-step clock: no latency to measure.
    if (!lockstep_) c.timing.add((t - timing.m_dfTime) * 1000.0);
    timing.m_dfVal = t;
    timing.m_dfVal2 = c.pacing;
    c.outbox.startPacketWith(timing);
    markDirty(c);
    first = 1;
  }
  if (lockstep_ && c.step_role == DBClient::StepRole::Undecided)
    lockStepDecide(c, messages.subspan(first));
  for (size_t i = first; i < messages.size(); ++i) {
    CMOOSMsg& m = messages[i];
    switch (m.m_cMsgType) {
      case MOOS_NOTIFY:
        if (lockstep_)
          lockStepNotify(c, m);
        else
          notify(&c, m);
        break;
      case MOOS_REGISTER:
        registerVar(c, m.m_sKey, m.m_dfVal);
        break;
      case MOOS_UNREGISTER:
        unregisterVar(c, m.m_sKey);
        break;
      case MOOS_WILDCARD_REGISTER:
        wildcardRegister(c, m);
        break;
      case MOOS_WILDCARD_UNREGISTER:
        wildcardUnregister(c, m);
        break;
      case MOOS_SERVER_REQUEST:
        serverRequest(c, m);
        break;
      default:  // NULL heartbeats, COMMAND (ignored by design, spec §3.4), stray types
        break;
    }
    if (c.cut_off) break;
  }
  if (lockstep_) lockStepAfterPacket(c);
  if (!c.async && !c.cut_off) {
    c.outbox.replyTo(t);
    markDirty(c);
  }
}

bool DBCore::admitToQueue(DBClient& c, size_t bytes) {
  if (c.cut_off) return false;
  const size_t queued = c.outbox.bytes();
  if (queued > 0 && queued + bytes > options_.max_client_queue) {
    c.cut_off = true;
    cut_off_.emplace_back(c.id, "outbound queue over its bound of " +
                                    std::to_string(options_.max_client_queue) + " bytes (" +
                                    std::to_string(queued) + " bytes not yet sent)");
    return false;
  }
  return true;
}

void DBCore::deliver(DBClient& c, const CMOOSMsg& msg, std::string_view& encoded,
                     const std::shared_ptr<const std::string>& shared) {
  const size_t size = msg.GetSizeInBytesWhenSerialised() + (shared ? shared->size() : 0);
  if (!admitToQueue(c, size)) return;
  // The first subscriber gets the message encoded straight into its outbox; the others copy
  // those bytes (they stay valid: no other outbox shares that buffer).
  if (shared) {
    if (encoded.empty())
      encoded = c.outbox.addShared(msg, shared);
    else
      c.outbox.addEncodedShared(encoded, shared);
  } else if (encoded.empty()) {
    encoded = c.outbox.add(msg);
  } else {
    c.outbox.addEncoded(encoded);
  }
  if (c.async && !c.hold_mail) markDirty(c);
}

std::shared_ptr<const std::string> DBCore::shareValue(std::string& value) {
  // The deleter runs on the event loop like everything else; the pool outlives the core if
  // a buffer is still being written when the core goes.
  return std::shared_ptr<const std::string>(
      new std::string(std::move(value)), [pool = value_pool_](const std::string* p) {
        constexpr size_t kKeep = 4;
        if (pool->free.size() < kKeep)
          pool->free.push_back(std::move(*const_cast<std::string*>(p)));
        delete p;
      });
}

// The recycled buffer keeps its old bytes: whoever fills it next (decoding, or a read
// straight into it) overwrites them, and not clearing it spares a memset of the whole value.
void DBCore::recycleInto(std::string& value) {
  if (value_pool_->free.empty()) return;
  value = std::move(value_pool_->free.back());
  value_pool_->free.pop_back();
}

void DBCore::prepareValueBuffer(std::string& slot, size_t n) {
  if (slot.capacity() < n) recycleInto(slot);
  slot.resize(n);
}

void DBCore::refreshFilterMatches(DBVariable& v, const std::string& writer) {
  if (v.filter_generation == filter_generation_ && v.filter_writer == writer) return;
  v.filter_generation = filter_generation_;
  v.filter_writer = writer;
  for (Subscription& s : v.subs) s.via_filter = false;
  // O(all stored filters), run only when the writer or the filter set changed.
  for (auto& [id, c] : clients_) {
    for (const WildcardFilter& f : c->filters) {
      if (!wildcardMatch(f.var_pattern, v.name) || !wildcardMatch(f.app_pattern, writer)) continue;
      Subscription& s = v.findOrAdd(c.get());
      s.via_filter = true;
      s.filter_interval = f.interval;
      break;  // the first matching filter decides the interval
    }
  }
}

void DBCore::notify(DBClient* from, CMOOSMsg& msg) {
  if (!isDataType(msg.m_cDataType)) return;
  DBVariable& v = variable(msg.m_sKey);
  if (!v.written()) {
    v.type = msg.m_cDataType;
  } else if (v.type != msg.m_cDataType) {
    if (!v.mismatch_logged)
      options_.log("type mismatch: " + msg.m_sSrc + " wrote " + std::string(1, msg.m_cDataType) +
                   " to " + v.name + " of type " + std::string(1, v.type) +
                   "; such writes are dropped");
    v.mismatch_logged = true;
    return;
  }
  const double t = clockNow();
  msg.m_cMsgType = MOOS_NOTIFY;
  if (msg.m_sOriginatingCommunity.empty()) msg.m_sOriginatingCommunity = options_.community;
  // Filters are tested on every write against its writer, not only on the first write
  // (docs/moosdb.md), so a pattern by source catches every variable that source writes.
  refreshFilterMatches(v, msg.m_sSrc);

  std::string_view encoded;
  std::shared_ptr<const std::string> shared;
  for (Subscription& s : v.subs) {
    if (!s.active()) continue;
    const double interval = s.effectiveInterval();
    if (interval > 0 && t - s.last_sent < interval) continue;  // skipped, not delayed
    s.last_sent = t;
    // A large value moves (no copy) into one shared buffer that every outbox and the store
    // refer to.
    if (!shared && msg.m_sVal.size() >= kShareValuesFrom) shared = shareValue(msg.m_sVal);
    deliver(*s.client, msg, encoded, shared);
  }

  const ClientId writer = from ? from->id : 0;
  if (from && v.last_writer_id != writer) from->published.insert(v.name);
  v.last_writer_id = writer;
  // Move assignment hands the old value's buffers back to `msg`, which the server reuses
  // for decoding, so a steady stream of writes allocates nothing.
  v.last = std::move(msg);
  if (shared) recycleInto(msg.m_sVal);  // msg is the caller's decode slot: give it capacity
  v.shared_value = std::move(shared);
  v.written_at = t;
  ++v.writes;
  v.updateFrequency(t);
}

void DBCore::queueCurrentValue(DBClient& c, DBVariable& v, double t) {
  CMOOSMsg m = v.last;
  m.m_cMsgType = MOOS_NOTIFY;
  m.m_nID = MOOS_ID_LIBRARY;
  m.m_dfVal2 = -1;
  if (m.m_cDataType == MOOS_DOUBLE)
    m.m_sVal.clear();
  else
    m.m_dfVal = -1;
  std::string_view encoded;
  deliver(c, m, encoded, m.m_cDataType == MOOS_DOUBLE ? nullptr : v.shared_value);
  if (Subscription* s = v.find(&c)) s->last_sent = t;
}

void DBCore::registerVar(DBClient& c, const std::string& name, double interval) {
  if (name.empty()) return;
  DBVariable& v = variable(name);
  Subscription& s = v.findOrAdd(&c);
  s.registered = true;
  s.interval = std::max(0.0, interval);
  if (v.written()) queueCurrentValue(c, v, clockNow());
}

void DBCore::unregisterVar(DBClient& c, const std::string& name) {
  auto it = vars_.find(name);
  if (it == vars_.end()) return;
  if (Subscription* s = it->second->find(&c)) s->registered = s->via_filter = false;
}

namespace {
WildcardFilter parseFilter(const std::string& spec) {
  WildcardFilter f;
  // Token names are case-sensitive in the original; tokParse is not, which only widens what
  // we accept.
  tokParse(spec, "AppPattern", ',', '=', f.app_pattern);
  tokParse(spec, "VarPattern", ',', '=', f.var_pattern);
  double interval = 0;
  if (tokParse(spec, "Interval", ',', '=', interval)) f.interval = std::max(0.0, interval);
  return f;
}
}  // namespace

void DBCore::wildcardRegister(DBClient& c, const CMOOSMsg& msg) {
  WildcardFilter f = parseFilter(msg.m_sVal);
  auto same = [&](const WildcardFilter& g) {
    return g.app_pattern == f.app_pattern && g.var_pattern == f.var_pattern;
  };
  auto it = std::find_if(c.filters.begin(), c.filters.end(), same);
  if (it != c.filters.end())
    it->interval = f.interval;
  else
    c.filters.push_back(f);
  ++filter_generation_;
  const double t = clockNow();
  for (DBVariable* v : sortedVariables()) {
    if (!wildcardMatch(f.var_pattern, v->name) || !wildcardMatch(f.app_pattern, v->last.m_sSrc))
      continue;
    Subscription& s = v->findOrAdd(&c);
    s.via_filter = true;
    s.filter_interval = f.interval;
    if (v->written()) queueCurrentValue(c, *v, t);
  }
}

void DBCore::wildcardUnregister(DBClient& c, const CMOOSMsg& msg) {
  const WildcardFilter f = parseFilter(msg.m_sVal);
  // Unlike the original, the filter itself goes too, so later variables stop matching.
  std::erase_if(c.filters, [&](const WildcardFilter& g) {
    return g.app_pattern == f.app_pattern && g.var_pattern == f.var_pattern;
  });
  ++filter_generation_;
  for (auto& [name, v] : vars_) {
    if (!wildcardMatch(f.var_pattern, name) || !wildcardMatch(f.app_pattern, v->last.m_sSrc))
      continue;
    if (Subscription* s = v->find(&c)) s->registered = s->via_filter = false;
  }
}

void DBCore::serverRequest(DBClient& c, const CMOOSMsg& msg) {
  const std::string& what = msg.m_sKey;
  const double t = clockNow();
  if (what == "ALL") {
    auto vars = sortedVariables();
    for (auto it = vars.rbegin(); it != vars.rend(); ++it) {
      const DBVariable& v = **it;
      CMOOSMsg m = v.last;
      if (v.shared_value) m.m_sVal = *v.shared_value;
      m.m_cMsgType = MOOS_NOTIFY;
      m.m_cDataType = v.type;
      m.m_sKey = v.name;
      m.m_nID = msg.m_nID;
      m.m_dfVal2 = v.freq;
      const double age = v.written_at - start_time_;
      m.m_dfTime = v.written_at < 0 || age < 0 ? -1 : age;
      c.outbox.add(m);
    }
  } else if (strContains(what, "PROC_SUMMARY")) {
    for (DBClient* other : clientsNewestFirst()) {
      CMOOSMsg m = dbMessage(MOOS_NOTIFY, MOOS_STRING, t - start_time_);
      m.m_nID = msg.m_nID;
      m.m_sKey = "PROC_SUMMARY";
      m.m_sSrc = db_name_;
      m.m_sVal = procSummary(*other);
      c.outbox.add(m);
    }
  } else if (strContains(what, "VAR_SUMMARY")) {
    std::string names;
    for (DBVariable* v : sortedVariables()) names += (names.empty() ? "" : ",") + v->name;
    CMOOSMsg m = dbMessage(MOOS_NOTIFY, MOOS_STRING, t);
    m.m_nID = msg.m_nID;
    m.m_sKey = "VAR_SUMMARY";
    m.m_sSrc = db_name_;
    m.m_sVal = names;
    c.outbox.add(m);
  } else if (strContains(what, "DB_CLEAR")) {
    clearAll();
    return;
  } else {
    return;
  }
  if (c.async) markDirty(c);
}

void DBCore::clearAll() {
  for (auto& [name, v] : vars_) {
    const std::string aux = v->last.m_sSrcAux;
    const std::string community = v->last.m_sOriginatingCommunity;
    v->last = CMOOSMsg();
    v->last.m_sSrcAux = aux;
    v->last.m_sOriginatingCommunity = community;
    v->shared_value.reset();
    v->written_at = -1;
    v->writes = v->writes_at_stamp = 0;
    v->freq = 0;
    v->last_writer_id = 0;
    v->mismatch_logged = false;
    v->filter_generation = 0;
  }
  for (auto& [id, c] : clients_) c->published.clear();
  start_time_ = clockNow();
}

void DBCore::post(const std::string& key, const std::string& value) {
  CMOOSMsg m = dbMessage(MOOS_NOTIFY, MOOS_STRING, clockNow());
  m.m_sKey = key;
  m.m_sSrc = db_name_;
  m.m_sVal = value;
  notify(nullptr, m);
}

void DBCore::post(const std::string& key, double value) {
  CMOOSMsg m = dbMessage(MOOS_NOTIFY, MOOS_DOUBLE, clockNow());
  m.m_sKey = key;
  m.m_sSrc = db_name_;
  m.m_dfVal = value;
  notify(nullptr, m);
}

void DBCore::publishStatus() {
  const double t = clockNow();
  post("DB_TIME", t);
  post("DB_UPTIME", t - start_time_);
  post("DB_CLIENTS", clientsReport());
  post("DB_VARSUMMARY", varSummaryReport());
  post("DB_QOS", qosReport());
  post("DB_RWSUMMARY", rwSummaryReport());
}

}  // namespace moos::db
