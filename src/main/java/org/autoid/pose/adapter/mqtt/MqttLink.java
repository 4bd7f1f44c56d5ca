package org.autoid.pose.adapter.mqtt;

import com.hivemq.client.mqtt.MqttClient;
import com.hivemq.client.mqtt.MqttClientBuilder;
import com.hivemq.client.mqtt.MqttClientExecutorConfig;
import com.hivemq.client.mqtt.MqttGlobalPublishFilter;
import com.hivemq.client.mqtt.datatypes.MqttQos;
import com.hivemq.client.mqtt.mqtt3.Mqtt3AsyncClient;
import com.hivemq.client.mqtt.mqtt3.Mqtt3ClientBuilder;
import com.hivemq.client.mqtt.mqtt5.Mqtt5AsyncClient;
import com.hivemq.client.mqtt.mqtt5.Mqtt5ClientBuilder;
import com.hivemq.client.mqtt.mqtt5.message.publish.Mqtt5PublishResult;

import java.time.Duration;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.Executor;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;

/**
 * One connection to the broker, on the HiveMQ MQTT client (docs/site.md says why this one):
 * connects in the background and reconnects by itself with back-off (200 ms doubling to 5 s),
 * carries a retained Last Will, credentials, and either a clean or a persistent session.
 * MQTT 5 by default; MQTT 3.1.1 for brokers that speak only that (the embedded demo broker).
 * Incoming messages go to one handler, registered before connecting, so messages the broker
 * queued for a persistent session are not missed on the first connect; subscriptions are
 * renewed on every connect (a restarted broker without persistence has forgotten them).
 */
public final class MqttLink implements AutoCloseable {
    public enum Version { V5, V3 }

    /** A received message. */
    public record Message(String topic, byte[] payload, boolean retained) {}

    /** The will: published (retained) by the broker when this connection dies without a DISCONNECT. */
    public record Will(String topic, byte[] payload) {}

    /** What to connect with. {@code sessionExpiry} zero: a clean session; else the session outlives disconnections that long. */
    public record Options(MqttUrl url, String clientId, MqttCredentials credentials, Will will, Duration sessionExpiry,
                          Version version, Executor nettyExecutor, int nettyThreads) {
        public Options {
            Objects.requireNonNull(url, "url");
            Objects.requireNonNull(clientId, "clientId");
            sessionExpiry = sessionExpiry == null ? Duration.ZERO : sessionExpiry;
            version = version == null ? Version.V5 : version;
        }

        public static Options of(MqttUrl url, String clientId) {
            return new Options(url, clientId, null, null, Duration.ZERO, Version.V5, null, 0);
        }

        public Options withCredentials(MqttCredentials c) {
            return new Options(url, clientId, c, will, sessionExpiry, version, nettyExecutor, nettyThreads);
        }

        public Options withWill(Will w) {
            return new Options(url, clientId, credentials, w, sessionExpiry, version, nettyExecutor, nettyThreads);
        }

        public Options withSessionExpiry(Duration d) {
            return new Options(url, clientId, credentials, will, d, version, nettyExecutor, nettyThreads);
        }

        public Options withVersion(Version v) {
            return new Options(url, clientId, credentials, will, sessionExpiry, v, nettyExecutor, nettyThreads);
        }

        /** Network threads of this client's own (the bench keeps the stations' and the aggregator's apart). */
        public Options withNetty(Executor executor, int threads) {
            return new Options(url, clientId, credentials, will, sessionExpiry, version, executor, threads);
        }
    }

    private final Options options;
    private final Mqtt5AsyncClient v5;
    private final Mqtt3AsyncClient v3;
    private final List<String> subscriptions = new CopyOnWriteArrayList<>();
    private final List<Runnable> onConnected = new CopyOnWriteArrayList<>();
    private final List<Consumer<Throwable>> onDisconnected = new CopyOnWriteArrayList<>();
    private final java.util.concurrent.ExecutorService inbound;
    /** Hands incoming work to {@link #inbound}; after close the client's last notices are dropped, not thrown at RxJava. */
    private final Executor inboundGate;
    private volatile boolean connected;
    private volatile boolean subscribed;
    private volatile boolean closed;
    private volatile Throwable lastFailure;

    public MqttLink(Options o, Consumer<Message> handler) {
        this.options = o;
        MqttClientBuilder b = MqttClient.builder().identifier(o.clientId()).serverHost(o.url().host()).serverPort(o.url().port())
                .automaticReconnect().initialDelay(200, TimeUnit.MILLISECONDS).maxDelay(5, TimeUnit.SECONDS).applyAutomaticReconnect()
                .addConnectedListener(ctx -> connected())
                .addDisconnectedListener(ctx -> disconnected(ctx.getCause()));
        if (o.url().tls()) b = b.sslWithDefaultConfig();
        // incoming messages are handled on a thread of their own, in order: not on the client's shared
        // scheduler, where they would queue behind every other client's acknowledgements
        inbound = handler == null ? null : java.util.concurrent.Executors.newSingleThreadExecutor(r -> {
            Thread t = new Thread(r, "mqtt-in-" + o.clientId());
            t.setDaemon(true);
            return t;
        });
        inboundGate = r -> {
            try {
                inbound.execute(r);
            } catch (java.util.concurrent.RejectedExecutionException closedAlready) {
                // the link is closed: the client's session-end notice has no one to go to
            }
        };
        if (o.nettyExecutor() != null) {
            b = b.executorConfig(MqttClientExecutorConfig.builder().nettyExecutor(o.nettyExecutor())
                    .nettyThreads(Math.max(1, o.nettyThreads())).build());
        }
        if (o.version() == Version.V5) {
            Mqtt5ClientBuilder b5 = b.useMqttVersion5();
            if (o.credentials() != null) {
                b5 = b5.simpleAuth().username(o.credentials().username()).password(pw(o.credentials())).applySimpleAuth();
            }
            if (o.will() != null) {
                b5 = b5.willPublish().topic(o.will().topic()).payload(o.will().payload()).qos(MqttQos.AT_LEAST_ONCE).retain(true)
                        .applyWillPublish();
            }
            v5 = b5.buildAsync();
            v3 = null;
            if (handler != null) {
                v5.publishes(MqttGlobalPublishFilter.ALL, p -> handler.accept(new Message(p.getTopic().toString(),
                        p.getPayloadAsBytes(), p.isRetain())), inboundGate);
            }
        } else {
            Mqtt3ClientBuilder b3 = b.useMqttVersion3();
            if (o.credentials() != null) {
                b3 = b3.simpleAuth().username(o.credentials().username()).password(pw(o.credentials())).applySimpleAuth();
            }
            if (o.will() != null) {
                b3 = b3.willPublish().topic(o.will().topic()).payload(o.will().payload()).qos(MqttQos.AT_LEAST_ONCE).retain(true)
                        .applyWillPublish();
            }
            v3 = b3.buildAsync();
            v5 = null;
            if (handler != null) {
                v3.publishes(MqttGlobalPublishFilter.ALL, p -> handler.accept(new Message(p.getTopic().toString(),
                        p.getPayloadAsBytes(), p.isRetain())), inboundGate);
            }
        }
    }

    private static byte[] pw(MqttCredentials c) {
        byte[] p = c.password();
        return p == null ? new byte[0] : p;
    }

    /** Listeners called on the client's thread at every (re)connection / loss. Add before {@link #start()}. */
    public void onConnected(Runnable r) {
        onConnected.add(r);
    }

    public void onDisconnected(Consumer<Throwable> c) {
        onDisconnected.add(c);
    }

    /** Subscribes (QoS 1) now if connected and again at every connection. */
    public void subscribe(String filter) {
        subscriptions.add(filter);
        if (connected) sendSubscribe(filter);
    }

    /** Starts connecting; returns at once (the client keeps trying until {@link #close()}). */
    public void start() {
        long expiry = options.sessionExpiry().toSeconds();
        if (v5 != null) {
            v5.connectWith().cleanStart(expiry == 0).sessionExpiryInterval(expiry).keepAlive(10).send()
                    .whenComplete((ack, ex) -> { if (ex != null) lastFailure = ex; });
        } else {
            v3.connectWith().cleanSession(expiry == 0).keepAlive(10).send()
                    .whenComplete((ack, ex) -> { if (ex != null) lastFailure = ex; });
        }
    }

    private void connected() {
        subscribed = false;
        connected = true;
        lastFailure = null;
        CompletableFuture<?>[] subs = subscriptions.stream().map(this::sendSubscribe).toArray(CompletableFuture[]::new);
        CompletableFuture.allOf(subs).whenComplete((v, ex) -> subscribed = ex == null);
        for (Runnable r : onConnected) r.run();
    }

    private void disconnected(Throwable cause) {
        boolean was = connected;
        connected = false;
        lastFailure = cause;
        if (!closed) for (Consumer<Throwable> c : onDisconnected) c.accept(cause);
    }

    private CompletableFuture<?> sendSubscribe(String filter) {
        if (v5 != null) return v5.subscribeWith().topicFilter(filter).qos(MqttQos.AT_LEAST_ONCE).send();
        return v3.subscribeWith().topicFilter(filter).qos(MqttQos.AT_LEAST_ONCE).send();
    }

    public boolean isConnected() {
        return connected;
    }

    /** Why the last connection attempt failed or the connection was lost (null while connected). */
    public Throwable lastFailure() {
        return lastFailure;
    }

    /** Waits until connected and subscribed; false when {@code timeout} passed first. */
    public boolean awaitConnected(Duration timeout) throws InterruptedException {
        long end = System.nanoTime() + timeout.toNanos();
        while (!connected || !subscribed) {
            if (System.nanoTime() > end) return false;
            Thread.sleep(20);
        }
        return true;
    }

    /**
     * Publishes; the future completes when the broker has acknowledged it (QoS 1) or the client
     * has sent it (QoS 0), exceptionally when it could not be delivered.
     */
    public CompletableFuture<Void> publish(String topic, byte[] payload, int qos, boolean retain) {
        MqttQos q = qos >= 1 ? MqttQos.AT_LEAST_ONCE : MqttQos.AT_MOST_ONCE;
        if (v5 != null) {
            return v5.publishWith().topic(topic).payload(payload).qos(q).retain(retain).send().thenApply(MqttLink::check5);
        }
        return v3.publishWith().topic(topic).payload(payload).qos(q).retain(retain).send().thenApply(p -> null);
    }

    private static Void check5(Mqtt5PublishResult r) {
        if (r.getError().isPresent()) throw new java.util.concurrent.CompletionException(r.getError().get());
        if (r instanceof Mqtt5PublishResult.Mqtt5Qos1Result q1 && q1.getPubAck().getReasonCode().isError()) {
            throw new java.util.concurrent.CompletionException(new IllegalStateException("broker refused: " + q1.getPubAck().getReasonCode()));
        }
        return null;
    }

    /** A clean DISCONNECT (no Last Will), waiting up to {@code timeout}; stops reconnecting. */
    public void close(Duration timeout) {
        closed = true;
        try {
            CompletableFuture<Void> f = v5 != null ? v5.disconnect() : v3.disconnect();
            f.get(timeout.toMillis(), TimeUnit.MILLISECONDS);
        } catch (Exception ignored) {
            // not connected, or the broker went away: nothing left to tell it
        }
        connected = false;
        if (inbound != null) inbound.shutdown();
    }

    @Override
    public void close() {
        close(Duration.ofSeconds(2));
    }

    public String clientId() {
        return options.clientId();
    }
}
