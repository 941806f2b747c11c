#!/usr/bin/env bash
# make_security.sh: the DDS-Security files of a flight (Fast DDS builtin
# plugins PKI-DH, Access-Permissions, AES-GCM-GMAC), made with openssl only.
#
#   scripts/make_security.sh DIR [--flight-id ID] [--observer NAME]... [--days N]
#
# DIR gets
#   identity_ca.cert.pem        CA of the participants' identities (ECDSA P-256)
#   permissions_ca.cert.pem     CA that signs governance and permissions (ECDSA P-256)
#   governance.xml, .p7s        every domain: no unauthenticated participant, join
#                               access control, discovery and liveliness encrypted,
#                               every topic with read/write access control, its
#                               metadata (submessages) and data encrypted
#   NODE/cert.pem, key.pem      identity of NODE (subject O=fahvsim, CN=NODE), for
#                               plant_node reference_node controller_node recorder_node
#                               and each --observer NAME
#   NODE/permissions.xml, .p7s  what NODE may publish and subscribe to (its own
#                               topics only, see below), in the partitions of
#                               flight ID only: "" (the default partition, where
#                               ROS 2 readers and the observable writers are),
#                               "fahv.ID" and "fahv_lockstep.ID"
#                               (transport/participant.hpp), so that no identity
#                               can publish into another flight or into a
#                               wildcard partition such as "fahv.*"
#   flight_id                   ID (default: "default", the nodes' flight id
#                               without --flight-id); fly.sh --security DIR flies
#                               that flight
#   private/*.key.pem           the two CA keys (keep them, or move them away once
#                               every identity is made: the nodes never read them)
# The .p7s files are the XML signed by the permissions CA (openssl smime -sign
# -text: S/MIME, text/plain), the form Fast DDS 2.9 reads. Node names are the
# participant names (libfahv/fahv/transport/topics.hpp); a node started with
# --security DIR reads DIR/<its name>/ and the three shared files.
#
# An --observer NAME identity may read every observable topic (rt/fahv/...,
# rt/clock) and publish nothing but ros_discovery_info: a trusted ROS 2 tool,
# or, in the tests, a participant with a valid certificate that must not be
# able to command the vehicle.
#
# Idempotent: a complete DIR is left as it is; identities missing from a
# complete CA are added (a new --observer). A DIR that has some but not all
# of its files is refused (exit 2), naming what is missing.
set -euo pipefail

die() { printf 'make_security: error: %s\n' "$*" >&2; exit 2; }
usage() { sed -n '5,5p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

dir="" days=3650 observers=() flight_id=""
while (($#)); do
  case "$1" in
    --flight-id)
      [[ "${2:-}" =~ ^[A-Za-z][A-Za-z0-9_]{0,39}$ ]] ||
        die "--flight-id '${2:-}': expected 1-40 letters, digits or '_', starting with a letter"
      flight_id="$2"; shift ;;
    --observer)
      [[ "${2:-}" =~ ^[A-Za-z][A-Za-z0-9_]{0,62}$ ]] ||
        die "--observer '${2:-}': expected a participant name (letters, digits, '_', a letter first)"
      observers+=("$2"); shift ;;
    --days) [[ "${2:-}" =~ ^[1-9][0-9]{0,4}$ ]] || die "--days '${2:-}': expected 1..99999"
      days="$2"; shift ;;
    -h|--help) usage; exit 0 ;;
    -*) usage >&2; die "unknown option '$1'" ;;
    *) [[ -z "$dir" ]] || die "one DIR only ('$dir', then '$1')"; dir="$1" ;;
  esac
  shift
done
[[ -n "$dir" ]] || { usage >&2; die "name the folder DIR"; }
command -v openssl >/dev/null || die "openssl is not installed (Debian package openssl; scripts/setup.sh)"

nodes=(plant_node reference_node controller_node recorder_node)
for o in "${observers[@]}"; do
  for n in "${nodes[@]}"; do [[ "$o" != "$n" ]] || die "--observer '$o' is a node name"; done
done
identities=("${nodes[@]}" "${observers[@]}")
ca_files=(identity_ca.cert.pem permissions_ca.cert.pem governance.xml governance.p7s flight_id
          private/identity_ca.key.pem private/permissions_ca.key.pem)
identity_files=(cert.pem key.pem permissions.xml permissions.p7s)

# --- what is there --------------------------------------------------------------
missing_ca=() missing_ids=() partial_ids=()
if [[ -e "$dir" && ! -d "$dir" ]]; then die "'$dir' exists and is not a folder"; fi
for f in "${ca_files[@]}"; do [[ -f "$dir/$f" ]] || missing_ca+=("$f"); done
for id in "${identities[@]}"; do
  n=0 absent=()
  for f in "${identity_files[@]}"; do [[ -f "$dir/$id/$f" ]] && n=$((n + 1)) || absent+=("$id/$f"); done
  if ((n == 0)); then missing_ids+=("$id")
  elif ((n < ${#identity_files[@]})); then partial_ids+=("${absent[@]}"); fi
done
fresh=0
if [[ ! -d "$dir" || -z "$(ls -A "$dir" 2>/dev/null)" ]]; then
  fresh=1
elif ((${#missing_ca[@]} || ${#partial_ids[@]})); then
  missing=("${missing_ca[@]}" "${partial_ids[@]}")
  die "'$dir' has part of the security files only; missing: ${missing[*]}" \
      "(remove the folder or choose another; nothing was changed)"
fi
# One flight per folder: its permissions name that flight's partitions.
if ((!fresh)); then
  made_for="$(<"$dir/flight_id")"
  [[ -z "$flight_id" || "$flight_id" == "$made_for" ]] ||
    die "--flight-id '$flight_id': '$dir' was made for flight '$made_for' (its identities' permissions name that flight's partitions; choose another folder)"
  flight_id="$made_for"
  if ((${#missing_ids[@]} == 0)); then
    printf 'make_security: %s is complete (%s; flight %s); nothing to do\n' "$dir" \
      "${identities[*]}" "$flight_id"
    exit 0
  fi
fi
[[ -n "$flight_id" ]] || flight_id=default

umask 077
mkdir -p "$dir/private"
dir="$(cd "$dir" && pwd)"
work="$(mktemp -d "$dir/.make_security.XXXXXX")"
trap 'rm -rf "$work"' EXIT
ossl() {  # openssl with its output kept for an error message
  if ! openssl "$@" > "$work/openssl.log" 2>&1; then
    cat "$work/openssl.log" >&2
    die "openssl $1 failed"
  fi
}
new_key() { ossl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1"; }
serial() { printf '0x%s' "$(openssl rand -hex 12)"; }
# Validity of the permission grants: from yesterday (Fast DDS reads the dates
# in local time) to the end of the certificates' validity.
not_before="$(date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S)"
not_after="$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)"

make_ca() {  # make_ca NAME "SUBJECT"
  new_key "$work/$1.key.pem"
  ossl req -new -x509 -sha256 -days "$days" -key "$work/$1.key.pem" -subj "$2" \
    -set_serial "$(serial)" \
    -addext "basicConstraints=critical,CA:TRUE" \
    -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" \
    -out "$work/$1.cert.pem"
  mv "$work/$1.key.pem" "$dir/private/$1.key.pem"
  mv "$work/$1.cert.pem" "$dir/$1.cert.pem"
}

sign() {  # sign XML P7S: S/MIME text/plain signed by the permissions CA
  ossl smime -sign -text -in "$1" -out "$work/signed.p7s" \
    -signer "$dir/permissions_ca.cert.pem" -inkey "$dir/private/permissions_ca.key.pem"
  mv "$work/signed.p7s" "$2"
}

# --- governance -----------------------------------------------------------------
write_governance() {
  cat > "$work/governance.xml" <<'EOF'
<?xml version="1.0" encoding="UTF-8"?>
<!-- fahvsim governance (scripts/make_security.sh): every DDS domain. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range><min>0</min><max>232</max></id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
  mv "$work/governance.xml" "$dir/governance.xml"
  sign "$dir/governance.xml" "$dir/governance.p7s"
}

# --- permissions ----------------------------------------------------------------
# DDS topic names (libfahv/fahv/transport/topics.hpp): "rt/fahv/X" on the
# observable lane, "fahv_lockstep/fahv/X" on the lockstep lane (state and
# control), "rt/fahv/<flight>/X" and "rt/fahv/<flight>/clock" with
# --namespaced. Patterns are fnmatch globs ('*' also matches '/').
publishes() {  # publishes NODE: one topic pattern a line
  case "$1" in
    plant_node)  # x_k on both lanes, its batch and monitor feeds, /clock, and the
                 # rescue of the controller's batch feed (lockstep/rescue_feed.hpp)
      printf '%s\n' fahv_lockstep/fahv/plant/state rt/fahv/plant/state \
        rt/fahv/_batch/plant/state rt/fahv/monitor/plant/state 'rt/fahv/*/plant/state' \
        rt/clock 'rt/fahv/*/clock' rt/fahv/_batch/control 'rt/fahv/*/_batch/control' ;;
    controller_node)  # u_k on both lanes, its feeds, and the rescue of the plant's batch feed
      printf '%s\n' fahv_lockstep/fahv/control rt/fahv/control rt/fahv/_batch/control \
        rt/fahv/monitor/control 'rt/fahv/*/control' \
        rt/fahv/_batch/plant/state 'rt/fahv/*/_batch/plant/state' ;;
    reference_node)
      printf '%s\n' rt/fahv/reference rt/fahv/_batch/reference rt/fahv/monitor/reference \
        'rt/fahv/*/reference' ;;
  esac
  printf '%s\n' ros_discovery_info  # every node announces itself to ros2 node list
}
subscribes() {  # subscribes NODE
  case "$1" in
    plant_node) printf '%s\n' fahv_lockstep/fahv/control rt/fahv/_batch/reference \
      'rt/fahv/*/_batch/reference' ;;
    controller_node) printf '%s\n' fahv_lockstep/fahv/plant/state rt/fahv/_batch/reference \
      'rt/fahv/*/_batch/reference' ;;
    reference_node) printf '%s\n' rt/clock 'rt/fahv/*/clock' ;;
    *) printf '%s\n' 'rt/fahv/*' rt/clock ros_discovery_info ;;  # recorder_node, observers
  esac
}
topics_xml() {  # topics_xml publishes|subscribes NODE
  echo "        <topics>"
  "$1" "$2" | while read -r t; do echo "          <topic>$t</topic>"; done
  echo "        </topics>"
  # The flight's partitions only (participant.hpp): the default one (ROS 2
  # readers, the observable writers, ros_discovery_info), fahv.<flight> and
  # fahv_lockstep.<flight>. Fast DDS 2.9 requires each partition of an
  # endpoint to match one of these patterns (Permissions.cpp check_rule:
  # StringMatching::matchPattern(permitted, partition)), locally when the
  # endpoint is created and remotely when it is discovered, so "fahv.*" or
  # "fahv.OTHER" is refused. The flight id has no '*' or '?' to widen them.
  echo "        <partitions><partition></partition><partition>fahv.$flight_id</partition><partition>fahv_lockstep.$flight_id</partition></partitions>"
}
write_identity() {  # write_identity NAME
  local id="$1" d="$dir/$1"
  mkdir -p "$work/$id"
  new_key "$work/$id/key.pem"
  ossl req -new -sha256 -key "$work/$id/key.pem" -subj "/O=fahvsim/CN=$id" -config /dev/null \
    -out "$work/$id/req.pem"
  cat > "$work/$id/ext" <<EOF
basicConstraints = critical, CA:FALSE
keyUsage = critical, digitalSignature, keyAgreement
EOF
  ossl x509 -req -sha256 -days "$days" -in "$work/$id/req.pem" \
    -CA "$dir/identity_ca.cert.pem" -CAkey "$dir/private/identity_ca.key.pem" \
    -set_serial "$(serial)" -extfile "$work/$id/ext" -out "$work/$id/cert.pem"
  local subject
  subject="$(openssl x509 -in "$work/$id/cert.pem" -noout -subject -nameopt RFC2253)"
  subject="${subject#subject=}"
  {
    echo '<?xml version="1.0" encoding="UTF-8"?>'
    echo "<!-- fahvsim permissions of $id (scripts/make_security.sh). -->"
    echo '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"'
    echo '     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">'
    echo '  <permissions>'
    echo "    <grant name=\"${id}_grant\">"
    echo "      <subject_name>$subject</subject_name>"
    echo "      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>"
    echo '      <allow_rule>'
    echo '        <domains><id_range><min>0</min><max>232</max></id_range></domains>'
    echo '        <publish>'
    topics_xml publishes "$id"
    echo '        </publish>'
    echo '        <subscribe>'
    topics_xml subscribes "$id"
    echo '        </subscribe>'
    echo '      </allow_rule>'
    echo '      <default>DENY</default>'
    echo '    </grant>'
    echo '  </permissions>'
    echo '</dds>'
  } > "$work/$id/permissions.xml"
  sign "$work/$id/permissions.xml" "$work/$id/permissions.p7s"
  mkdir -p "$d"
  mv "$work/$id/key.pem" "$work/$id/cert.pem" "$work/$id/permissions.xml" \
    "$work/$id/permissions.p7s" "$d/"
}

if ((fresh)); then
  make_ca identity_ca "/O=fahvsim/CN=fahvsim identity CA"
  make_ca permissions_ca "/O=fahvsim/CN=fahvsim permissions CA"
  write_governance
  printf '%s\n' "$flight_id" > "$dir/flight_id"
  missing_ids=("${identities[@]}")
fi
for id in "${missing_ids[@]}"; do write_identity "$id"; done
# The nodes read everything but the CA keys: readable by this user only.
chmod 700 "$dir/private"
printf 'make_security: %s: %s (identities: %s; flight %s)\n' "$dir" \
  "$( ((fresh)) && echo "made a CA, governance and permissions" || echo "added identities")" \
  "${missing_ids[*]}" "$flight_id"
