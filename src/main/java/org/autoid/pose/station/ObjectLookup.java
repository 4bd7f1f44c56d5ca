package org.autoid.pose.station;

import org.autoid.pose.adapter.ons.OnsResolver;
import org.autoid.pose.adapter.pml.PmlClient;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.EpcClass;
import org.autoid.pose.core.autoid.ObjectInfo;

import java.net.URI;
import java.time.Duration;
import java.time.Instant;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.function.Consumer;

/**
 * EPC → ObjectInfo through ONS and PML, asynchronously, cached per EPC class (the PML describes a
 * product class, not one box). {@link #state} never blocks: it answers from the cache and starts
 * a lookup on a lookup thread when there is none, or when the last one failed more than
 * {@code retry} ago. The URLs ONS returns are tried in order; the whole lookup fails after
 * {@code timeout}.
 */
final class ObjectLookup implements AutoCloseable {
    private final OnsResolver ons;
    private final PmlClient pml;
    private final Duration timeout, retry;
    private final Consumer<ObjectInfoEvent> listener;
    private final ConcurrentHashMap<EpcClass, LookupState> cache = new ConcurrentHashMap<>();
    private final ExecutorService executor = Executors.newCachedThreadPool(r -> {
        Thread t = new Thread(r, "station-lookup");
        t.setDaemon(true);
        return t;
    });

    ObjectLookup(OnsResolver ons, PmlClient pml, Duration timeout, Duration retry, Consumer<ObjectInfoEvent> listener) {
        this.ons = ons;
        this.pml = pml;
        this.timeout = timeout;
        this.retry = retry;
        this.listener = listener;
    }

    /** The cached state for {@code epc}'s class, starting a lookup when needed. */
    LookupState state(Epc epc, String epcHex) {
        EpcClass cls = epc.epcClass();
        boolean[] start = {false};
        LookupState s = cache.compute(cls, (k, old) -> {
            if (old == null || (old instanceof LookupState.Failed f && System.nanoTime() - f.atNanos() >= retry.toNanos())) {
                start[0] = true;
                return new LookupState.Pending();
            }
            return old;
        });
        if (start[0]) start(epc, epcHex, cls);
        return s;
    }

    /** The cached state, without starting anything; null when never asked. */
    LookupState peek(Epc epc) {
        return cache.get(epc.epcClass());
    }

    /** The ObjectInfo per EPC class known so far. */
    java.util.Map<EpcClass, LookupState> snapshot() {
        return java.util.Map.copyOf(cache);
    }

    private void start(Epc epc, String epcHex, EpcClass cls) {
        long t0 = System.nanoTime();
        CompletableFuture<ObjectInfo> f;
        try {
            f = CompletableFuture.supplyAsync(() -> fetch(epc), executor);
        } catch (java.util.concurrent.RejectedExecutionException e) {
            cache.put(cls, new LookupState.Failed("station stopped", System.nanoTime()));
            return;
        }
        f.orTimeout(timeout.toMillis(), TimeUnit.MILLISECONDS).whenComplete((info, err) -> {
            double ms = (System.nanoTime() - t0) / 1e6;
            if (info != null) {
                cache.put(cls, new LookupState.Found(info));
                listener.accept(new ObjectInfoEvent(Instant.now(), epcHex, Optional.of(info.withEpc(epc)), "", ms));
            } else {
                Throwable c = err instanceof CompletionException && err.getCause() != null ? err.getCause() : err;
                String msg = c instanceof TimeoutException
                        ? "ONS/PML lookup for " + epc.toPureUri() + " took longer than " + timeout.toMillis() + " ms"
                        : (c.getMessage() != null ? c.getMessage() : c.toString());
                cache.put(cls, new LookupState.Failed(msg, System.nanoTime()));
                listener.accept(new ObjectInfoEvent(Instant.now(), epcHex, Optional.empty(), msg, ms));
            }
        });
    }

    private ObjectInfo fetch(Epc epc) {
        List<URI> urls = ons.resolve(epc);
        RuntimeException first = null;
        for (URI u : urls) {
            try {
                return pml.load(u);
            } catch (RuntimeException e) {
                if (first == null) first = e;
            }
        }
        throw first != null ? first : new IllegalStateException("ONS gave no URL for " + epc.toPureUri());
    }

    @Override
    public void close() {
        executor.shutdownNow();
    }
}
