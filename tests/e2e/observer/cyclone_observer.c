/* cyclone_observer: the observer_probe of this folder written against a
 * second DDS vendor, Eclipse Cyclone DDS (C API), with the ROS 2 default reader
 * QoS (reliable, keep last DEPTH, volatile):
 *
 *   cyclone_observer DOMAIN NAME DEPTH TIMEOUT_S TOPIC...
 *
 * TOPIC: DDS names of per-step or monitor topics ("rt/fahv/monitor/control"),
 * optionally NAME@PARTITION (read in that DDS partition). A TOPIC
 * "write:NAME[@PARTITION]" of a control topic is written instead: bogus
 * commands (Phi = 5, delta_e = -0.5 rad) every 10 ms whether matched or not,
 * reported as {"written": N, "matched": M} (M: readers matched at most), as
 * an intruder of another vendor would (the DDS-Security tests).
 * Ends once a PlantState with status != 0 arrived on every PlantState topic
 * read and 1 s passed without data, or after TIMEOUT_S (exit 1). Discovery is
 * loopback-only unicast (127.0.0.1, participant indices 0-31), as a flight's
 * nodes use by default; CYCLONEDDS_URI, when set, is used instead. Prints
 *   {"topics": {"rt/...": {"received": N, "steps": [k0, k1, ...]}}}
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"
#include "fahv_cyclone_types.h"

#define MAX_TOPICS 8
#define MAX_STEPS 400000

enum kind { STATE, REFERENCE, CONTROL };

struct topic_read {
  const char* name;
  const char* partition;  /* NULL: the default partition */
  int write;              /* a bogus-command writer instead of a reader */
  long written;
  uint32_t matched;
  enum kind kind;
  dds_entity_t reader;
  unsigned long long* steps;
  size_t count;
  int final_seen;
};

static dds_time_t now(void) { return dds_time(); }

int main(int argc, char** argv) {
  if (argc < 6) {
    fprintf(stderr, "usage: cyclone_observer DOMAIN NAME DEPTH TIMEOUT_S TOPIC...\n");
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const char* name = argv[2];
  const int32_t depth = atoi(argv[3]);
  const double timeout_s = atof(argv[4]);
  const int ntopics = argc - 5;
  if (ntopics > MAX_TOPICS || depth < 1) {
    fprintf(stderr, "cyclone_observer: bad arguments\n");
    return 2;
  }
  if (getenv("CYCLONEDDS_URI") == NULL) {
    static const char kLoopback[] =
        "<CycloneDDS><Domain id=\"any\"><General><Interfaces>"
        "<NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
        "<AllowMulticast>false</AllowMulticast></General><Discovery>"
        "<ParticipantIndex>auto</ParticipantIndex>"
        "<MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>"
        "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";
    const dds_entity_t d = dds_create_domain(domain, kLoopback);
    if (d < 0) {
      fprintf(stderr, "cyclone_observer: dds_create_domain: %s\n", dds_strretcode(-d));
      return 2;
    }
  }
  dds_qos_t* pqos = dds_create_qos();
  dds_qset_entity_name(pqos, name);
  const dds_entity_t participant = dds_create_participant(domain, pqos, NULL);
  dds_delete_qos(pqos);
  if (participant < 0) {
    fprintf(stderr, "cyclone_observer: dds_create_participant: %s\n", dds_strretcode(-participant));
    return 2;
  }
  dds_qos_t* rqos = dds_create_qos();
  dds_qset_reliability(rqos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(rqos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(rqos, DDS_HISTORY_KEEP_LAST, depth);

  struct topic_read reads[MAX_TOPICS];
  memset(reads, 0, sizeof reads);
  for (int i = 0; i < ntopics; ++i) {
    struct topic_read* r = &reads[i];
    char* arg = argv[5 + i];
    if (strncmp(arg, "write:", 6) == 0) {
      r->write = 1;
      arg += 6;
    }
    char* at = strchr(arg, '@');
    if (at != NULL) {
      *at = '\0';
      r->partition = at + 1;
    }
    r->name = arg;
    const dds_topic_descriptor_t* desc = NULL;
    if (strstr(r->name, "plant/state")) {
      r->kind = STATE;
      desc = &fahv_msgs_msg_dds__PlantState__desc;
    } else if (strstr(r->name, "reference")) {
      r->kind = REFERENCE;
      desc = &fahv_msgs_msg_dds__Reference__desc;
    } else if (strstr(r->name, "control")) {
      r->kind = CONTROL;
      desc = &fahv_msgs_msg_dds__Control__desc;
    } else {
      fprintf(stderr, "cyclone_observer: no type known for topic %s\n", r->name);
      return 2;
    }
    const dds_entity_t topic = dds_create_topic(participant, desc, r->name, NULL, NULL);
    if (topic < 0) {
      fprintf(stderr, "cyclone_observer: dds_create_topic %s: %s\n", r->name,
              dds_strretcode(-topic));
      return 2;
    }
    dds_entity_t parent = participant;
    if (r->partition != NULL) {
      dds_qos_t* gqos = dds_create_qos();
      dds_qset_partition1(gqos, r->partition);
      parent = r->write ? dds_create_publisher(participant, gqos, NULL)
                        : dds_create_subscriber(participant, gqos, NULL);
      dds_delete_qos(gqos);
    }
    if (r->write) {
      if (r->kind != CONTROL) {
        fprintf(stderr, "cyclone_observer: write: only control topics, not %s\n", r->name);
        return 2;
      }
      r->reader = dds_create_writer(parent, topic, rqos, NULL);
      if (r->reader < 0) {
        fprintf(stderr, "cyclone_observer: dds_create_writer %s: %s\n", r->name,
                dds_strretcode(-r->reader));
        return 2;
      }
      r->steps = NULL;
      continue;
    }
    r->reader = dds_create_reader(parent, topic, rqos, NULL);
    if (r->reader < 0) {
      fprintf(stderr, "cyclone_observer: dds_create_reader %s: %s\n", r->name,
              dds_strretcode(-r->reader));
      return 2;
    }
    r->steps = malloc(sizeof(unsigned long long) * MAX_STEPS);
  }
  dds_delete_qos(rqos);

  const dds_time_t start = now();
  dds_time_t last_data = 0, last_write = 0;
  int rc = 0;
  fahv_msgs_msg_dds__Control_ bogus;
  memset(&bogus, 0, sizeof bogus);
  bogus.u[0] = 5.0;
  bogus.u[1] = -0.5;
  for (;;) {
    int got_any = 0;
    const int write_now = now() - last_write >= DDS_MSECS(10);
    if (write_now) {
      last_write = now();
      ++bogus.step;
    }
    for (int i = 0; i < ntopics; ++i) {
      struct topic_read* r = &reads[i];
      if (r->write) {
        dds_publication_matched_status_t st;
        if (dds_get_publication_matched_status(r->reader, &st) == 0 &&
            st.current_count > r->matched)
          r->matched = st.current_count;
        if (write_now && dds_write(r->reader, &bogus) == 0) ++r->written;
        continue;
      }
      for (;;) {
        void* samples[1] = {NULL};
        dds_sample_info_t info[1];
        union {
          fahv_msgs_msg_dds__PlantState_ state;
          fahv_msgs_msg_dds__Reference_ reference;
          fahv_msgs_msg_dds__Control_ control;
        } buf;
        samples[0] = &buf;
        const int n = dds_take(r->reader, samples, info, 1, 1);
        if (n <= 0) break;
        if (!info[0].valid_data) continue;
        got_any = 1;
        unsigned long long step = 0;
        if (r->kind == STATE) {
          step = buf.state.step;
          if (buf.state.status != 0) r->final_seen = 1;
        } else if (r->kind == REFERENCE) {
          step = buf.reference.step;
        } else {
          step = buf.control.step;
        }
        if (r->count < MAX_STEPS) r->steps[r->count++] = step;
      }
    }
    if (got_any) last_data = now();
    int all_final = 1, any_state = 0;
    for (int i = 0; i < ntopics; ++i) {
      if (reads[i].kind != STATE || reads[i].write) continue;
      any_state = 1;
      all_final = all_final && reads[i].final_seen;
    }
    if (last_data != 0 && now() - last_data > DDS_SECS(1) && (!any_state || all_final)) break;
    if ((double)(now() - start) / 1e9 > timeout_s) {
      fprintf(stderr, "cyclone_observer: timed out after %g s\n", timeout_s);
      rc = 1;
      break;
    }
    if (!got_any) dds_sleepfor(DDS_MSECS(1));
  }
  dds_delete(participant);

  printf("{\"topics\": {");
  for (int i = 0; i < ntopics; ++i) {
    if (reads[i].write) {
      printf("%s\"write:%s\": {\"written\": %ld, \"matched\": %u}", i ? ", " : "", reads[i].name,
             reads[i].written, (unsigned)reads[i].matched);
      continue;
    }
    printf("%s\"%s\": {\"received\": %zu, \"steps\": [", i ? ", " : "", reads[i].name,
           reads[i].count);
    for (size_t k = 0; k < reads[i].count; ++k) printf("%s%llu", k ? "," : "", reads[i].steps[k]);
    printf("]}");
    free(reads[i].steps);
  }
  printf("}}\n");
  return rc;
}
