# Sourced by scripts/setup-debian.sh and scripts/qgis-latest.sh: a field (URIs, Signed-By) of the machine's
# own apt entry for its Debian release, from which another suite's entry is derived, so that no mirror is
# ever named in this repository.
#   debian_field FIELD CODENAME   prints the field's first value, or nothing
debian_field() {
    local field=$1 codename=$2 value=""
    if [ -f /etc/apt/sources.list.d/debian.sources ]; then
        value=$(awk -v f="$field:" -v s="$codename" '
            $1==f {v=$2} /^Suites:/ {for (i=2;i<=NF;i++) if ($i==s) ok=1}
            /^$/ {if (ok && !found) {print v; found=1} ok=0; v=""}
            END {if (ok && !found) print v}' /etc/apt/sources.list.d/debian.sources)
    fi
    if [ -z "$value" ] && [ "$field" = URIs ] && [ -f /etc/apt/sources.list ]; then
        value=$(awk -v s="$codename" '$1=="deb" && $3==s {print $2; exit}' /etc/apt/sources.list)
    fi
    echo "$value"
}
