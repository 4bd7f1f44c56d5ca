package org.autoid.pose.adapter.ons;

import org.autoid.pose.core.autoid.NaptrRecord;

import java.time.Clock;
import java.time.Instant;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentHashMap;

/**
 * Keeps each name's NAPTR answer for its TTL (the smallest TTL of its records, RFC 2181 §5.2), so
 * repeated reads of the same EPC class cost one query. Failures and empty answers are not
 * cached; concurrent lookups of one name share one query.
 */
final class CachingNaptrQuery implements NaptrQuery {
    private record Entry(CompletableFuture<List<NaptrRecord>> answer, Instant expires) {}

    private final NaptrQuery delegate;
    private final Clock clock;
    private final Map<String, Entry> entries = new ConcurrentHashMap<>();

    CachingNaptrQuery(NaptrQuery delegate, Clock clock) {
        this.delegate = delegate;
        this.clock = clock;
    }

    @Override
    public CompletableFuture<List<NaptrRecord>> query(String domain) {
        String key = domain.toLowerCase(java.util.Locale.ROOT);
        Entry e = entries.compute(key, (k, old) -> {
            if (old != null && (!old.answer().isDone() || clock.instant().isBefore(old.expires()))) return old;
            return new Entry(delegate.query(domain), Instant.MAX);
        });
        if (e.expires().equals(Instant.MAX)) {
            e.answer().whenComplete((records, error) -> {
                if (error != null || records.isEmpty()) {
                    entries.remove(key, e);
                } else {
                    long ttl = records.stream().mapToLong(NaptrRecord::ttlSeconds).min().orElse(0);
                    entries.replace(key, e, new Entry(e.answer(), clock.instant().plusSeconds(ttl)));
                }
            });
        }
        return e.answer();
    }
}
