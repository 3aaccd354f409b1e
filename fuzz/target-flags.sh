# Sourced by tools/fuzz-smoke.sh and fuzz/campaign.sh: the libFuzzer flags of one target,
# beside the run's own (time, seed, corpus, artifacts). Every target: its dictionary
# (fuzz/<target>.dict, else fuzz/special.dict). The kernel targets: an input slower than 10 s
# or more than 4 GB is a finding. The file readers (fuzz_mesh, fuzz_scene_file): inputs up to
# 64 KB, each of which must cost milliseconds and megabytes, so an input slower than 2 s, a
# process above 2 GB or one allocation above 256 MB is a finding (a reader that trusts a count).
raykit_fuzz_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
raykit_fuzz_target_flags() {
  local target=$1 dict=$raykit_fuzz_dir/special.dict
  [[ -f $raykit_fuzz_dir/$target.dict ]] && dict=$raykit_fuzz_dir/$target.dict
  case $target in
    fuzz_mesh|fuzz_scene_file)
      echo "-dict=$dict -timeout=2 -rss_limit_mb=2048 -malloc_limit_mb=256 -max_len=65536" ;;
    *)
      echo "-dict=$dict -timeout=10 -rss_limit_mb=4096" ;;
  esac
}
